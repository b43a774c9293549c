// libFuzzer target: the body of an OpenAI-compatible chat endpoint's reply ->
// choices[0].message.content (endpoint::ParseChatReply), and what an error quotes of it
// (ChatClient::Excerpt). Neither throws: any exception, crash or sanitizer report is a
// finding, and so is content or an error text that is not valid UTF-8 (both go into traces and
// records, which are JSON) or not one line.

#include <cstddef>
#include <cstdint>
#include <string>

#include "common/config/text_file.h"
#include "controllers/tts/endpoint/chat_client.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  // No server is contacted: the client only masks and quotes.
  static const tts::endpoint::ChatClient client({"http://127.0.0.1:1", "fuzz", "", 1, 0, 16});
  const std::string body(reinterpret_cast<const char*>(data), size);
  const auto content = tts::endpoint::ParseChatReply(body);
  if (content && tts::config::FirstInvalidUtf8Line(*content) != 0) __builtin_trap();
  const std::string quoted = client.Excerpt(body);
  if (tts::config::FirstInvalidUtf8Line(quoted) != 0 || quoted.find('\n') != std::string::npos) __builtin_trap();
  return 0;
}
