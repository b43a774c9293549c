#pragma once
// A client of an OpenAI-compatible chat endpoint (vLLM, llama.cpp server, Ollama, OpenAI):
// POST {base_url}/v1/chat/completions with a JSON body, the answer is
// choices[0].message.content. Shared by the endpoint verifier and (later) the planner's
// endpoint generator. libcurl underneath; each request has a timeout and is retried on
// transport errors, timeouts and HTTP 5xx/429.
//
// The API key is read from the environment variable the config names, once, at construction;
// it is sent only as the Authorization header and never appears in a result, an error, a log
// line or a record (any echo of it in a server's reply is masked before it is shown).

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace tts::endpoint {

struct ChatClientConfig {
  std::string base_url;     // e.g. http://127.0.0.1:8000 (the /v1/chat/completions path is added)
  std::string model;        // the served model's name
  std::string api_key_env;  // name of the environment variable holding the key; "" = no key
  double timeout_s = 30;    // per attempt, connection included
  int retries = 2;          // further attempts after a failed one
  int max_tokens = 16;
};

struct ChatResult {
  bool ok = false;
  std::string content;  // choices[0].message.content when ok
  std::string error;    // why not, when !ok (never contains the key)
  int attempts = 0;
};

class ChatClient {
 public:
  // Throws std::invalid_argument when base_url or model is empty, or timeout_s <= 0 or retries < 0.
  explicit ChatClient(ChatClientConfig config);
  ~ChatClient();
  ChatClient(const ChatClient&) = delete;
  ChatClient& operator=(const ChatClient&) = delete;

  // `body` without "model" (added here); e.g. {"messages": [...], "temperature": 0}. Never throws
  // for a failed request or a reply without content: that is a result with ok = false.
  ChatResult Complete(nlohmann::json body) const;
  const ChatClientConfig& config() const { return config_; }
  bool has_key() const { return !key_.empty(); }
  // `text` with every occurrence of the key replaced by "***".
  std::string Mask(std::string text) const;
  // What an error shows of a server's reply: masked, then one line of at most 200 bytes, valid
  // UTF-8 whatever the server sent (errors end up in traces and records, which are JSON).
  std::string Excerpt(const std::string& reply) const;

 private:
  ChatClientConfig config_;
  std::string key_;
};

// choices[0].message.content of a chat completion's reply body, when the body is a JSON object
// that has it as a string; nullopt otherwise (not JSON, no choices, content null or not a
// string). Never throws: what a server sends is input, not a programmer error.
std::optional<std::string> ParseChatReply(const std::string& body);

// A user message of text followed by images (PNG bytes), as data: URLs.
nlohmann::json UserMessageWithImages(const std::string& text, const std::vector<std::vector<uint8_t>>& pngs);

}  // namespace tts::endpoint
