#include "controllers/tts/endpoint/chat_client.h"

#include <curl/curl.h>

#include <cstdlib>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>

#include "common/config/text_file.h"
#include "controllers/tts/endpoint/base64.h"

namespace tts::endpoint {

namespace {

void GlobalInit() {
  static std::once_flag once;
  std::call_once(once, [] { curl_global_init(CURL_GLOBAL_DEFAULT); });
}

size_t Append(char* data, size_t size, size_t n, void* out) {
  static_cast<std::string*>(out)->append(data, size * n);
  return size * n;
}

struct CurlDeleter {
  void operator()(CURL* c) const { curl_easy_cleanup(c); }
};
struct SlistDeleter {
  void operator()(curl_slist* s) const { curl_slist_free_all(s); }
};

}  // namespace

ChatClient::ChatClient(ChatClientConfig config) : config_(std::move(config)) {
  if (config_.base_url.empty()) throw std::invalid_argument("chat endpoint: base_url is empty");
  if (config_.model.empty()) throw std::invalid_argument("chat endpoint: model is empty");
  if (!(config_.timeout_s > 0)) throw std::invalid_argument("chat endpoint: timeout_s must be > 0");
  if (config_.retries < 0) throw std::invalid_argument("chat endpoint: retries must be >= 0");
  while (!config_.base_url.empty() && config_.base_url.back() == '/') config_.base_url.pop_back();
  if (!config_.api_key_env.empty()) {
    const char* k = std::getenv(config_.api_key_env.c_str());
    if (k != nullptr) key_ = k;
  }
  GlobalInit();
}

ChatClient::~ChatClient() = default;

std::string ChatClient::Excerpt(const std::string& reply) const { return config::OneLineExcerpt(Mask(reply), 200); }

std::string ChatClient::Mask(std::string text) const {
  if (key_.empty()) return text;
  for (size_t p = text.find(key_); p != std::string::npos; p = text.find(key_, p + 3))
    text.replace(p, key_.size(), "***");
  return text;
}

ChatResult ChatClient::Complete(nlohmann::json body) const {
  body["model"] = config_.model;
  if (!body.contains("max_tokens")) body["max_tokens"] = config_.max_tokens;
  const std::string payload = body.dump();
  const std::string url = config_.base_url + "/v1/chat/completions";
  ChatResult result;
  for (int attempt = 0; attempt <= config_.retries; ++attempt) {
    result.attempts = attempt + 1;
    std::unique_ptr<CURL, CurlDeleter> curl(curl_easy_init());
    if (!curl) {
      result.error = "cannot create a libcurl handle";
      return result;
    }
    std::unique_ptr<curl_slist, SlistDeleter> headers(curl_slist_append(nullptr, "Content-Type: application/json"));
    if (!key_.empty()) {
      headers.reset(curl_slist_append(headers.release(), ("Authorization: Bearer " + key_).c_str()));
    }
    std::string reply;
    curl_easy_setopt(curl.get(), CURLOPT_URL, url.c_str());
    curl_easy_setopt(curl.get(), CURLOPT_HTTPHEADER, headers.get());
    curl_easy_setopt(curl.get(), CURLOPT_POSTFIELDS, payload.c_str());
    curl_easy_setopt(curl.get(), CURLOPT_POSTFIELDSIZE, static_cast<long>(payload.size()));
    curl_easy_setopt(curl.get(), CURLOPT_WRITEFUNCTION, Append);
    curl_easy_setopt(curl.get(), CURLOPT_WRITEDATA, &reply);
    curl_easy_setopt(curl.get(), CURLOPT_TIMEOUT_MS, static_cast<long>(config_.timeout_s * 1000));
    curl_easy_setopt(curl.get(), CURLOPT_NOSIGNAL, 1L);
    const CURLcode rc = curl_easy_perform(curl.get());
    if (rc != CURLE_OK) {
      result.error = Mask(std::string("request to ") + url + " failed: " + curl_easy_strerror(rc));
      continue;  // transport error or timeout: retry
    }
    long status = 0;
    curl_easy_getinfo(curl.get(), CURLINFO_RESPONSE_CODE, &status);
    if (status != 200) {
      result.error = Mask(url + " answered HTTP " + std::to_string(status) + ": ") + Excerpt(reply);
      if (status >= 500 || status == 429) continue;
      return result;  // 4xx: retrying will not help
    }
    if (auto content = ParseChatReply(reply)) {
      result.content = std::move(*content);
      result.ok = true;
      result.error.clear();
    } else {
      result.error = Mask(url + ": reply has no choices[0].message.content: ") + Excerpt(reply);
    }
    return result;  // a reply that is no chat completion is not retried: the server meant it
  }
  return result;
}

std::optional<std::string> ParseChatReply(const std::string& body) {
  const auto j = nlohmann::json::parse(body, nullptr, /*allow_exceptions=*/false);
  if (!j.is_object()) return std::nullopt;
  const auto choices = j.find("choices");
  if (choices == j.end() || !choices->is_array() || choices->empty()) return std::nullopt;
  const auto& first = (*choices)[0];
  if (!first.is_object()) return std::nullopt;
  const auto message = first.find("message");
  if (message == first.end() || !message->is_object()) return std::nullopt;
  const auto content = message->find("content");
  if (content == message->end() || !content->is_string()) return std::nullopt;
  return content->get<std::string>();
}

nlohmann::json UserMessageWithImages(const std::string& text, const std::vector<std::vector<uint8_t>>& pngs) {
  nlohmann::json content = nlohmann::json::array();
  content.push_back({{"type", "text"}, {"text", text}});
  for (const auto& png : pngs) {
    content.push_back({{"type", "image_url"}, {"image_url", {{"url", "data:image/png;base64," + Base64Encode(png)}}}});
  }
  return {{"role", "user"}, {"content", content}};
}

}  // namespace tts::endpoint
