// libFuzzer target: the body of an OpenAI-compatible chat endpoint's HTTP 200 reply ->
// choices[0].message.content (endpoint::ParseChatReply). It never throws: any exception,
// crash or sanitizer report is a finding, and so is content that is not valid UTF-8 (it goes
// into traces and records, which are JSON).

#include <cstddef>
#include <cstdint>
#include <string>

#include "common/config/text_file.h"
#include "controllers/tts/endpoint/chat_client.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string body(reinterpret_cast<const char*>(data), size);
  const auto content = tts::endpoint::ParseChatReply(body);
  if (content && tts::config::FirstInvalidUtf8Line(*content) != 0) __builtin_trap();
  return 0;
}
