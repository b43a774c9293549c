#include "controllers/tts/endpoint/chat_client.h"

#include <cstdlib>

#include <gtest/gtest.h>

#include "common/config/text_file.h"
#include "controllers/tts/endpoint/base64.h"
#include "tests/controllers/tts/endpoint/stub_chat_server.h"

namespace tts::endpoint {
namespace {

constexpr const char* kKeyEnv = "TTS_CHAT_CLIENT_TEST_KEY";
constexpr const char* kKey = "sk-test-SECRET-4711";

ChatClientConfig Config(const std::string& url) {
  ChatClientConfig c;
  c.base_url = url;
  c.model = "stub-model";
  c.api_key_env = kKeyEnv;
  c.timeout_s = 2;
  c.retries = 1;
  return c;
}

nlohmann::json Hello() { return {{"messages", {{{"role", "user"}, {"content", "hello"}}}}}; }

TEST(Base64, EncodesWithPadding) {
  EXPECT_EQ(Base64Encode({}), "");
  EXPECT_EQ(Base64Encode({'f'}), "Zg==");
  EXPECT_EQ(Base64Encode({'f', 'o'}), "Zm8=");
  EXPECT_EQ(Base64Encode({'f', 'o', 'o'}), "Zm9v");
  EXPECT_EQ(Base64Encode({'f', 'o', 'o', 'b', 'a', 'r'}), "Zm9vYmFy");
}

TEST(ParseChatReply, ReadsTheFirstChoicesContentAndRefusesEverythingElse) {
  EXPECT_EQ(ParseChatReply(R"({"choices": [{"message": {"role": "assistant", "content": " on\n"}}]})"), " on\n");
  EXPECT_EQ(ParseChatReply(R"({"choices": [{"message": {"content": "a"}}, {"message": {"content": "b"}}]})"), "a");
  for (const char* body : {"", "not json", "[]", "{}", R"({"choices": []})", R"({"choices": {"0": 1}})",
                           R"({"choices": [1]})", R"({"choices": [{"message": "on"}]})",
                           R"({"choices": [{"message": {"content": null}}]})", R"({"choices": [{"message": {"content": 3}}]})",
                           R"({"choices": [{"message": {"content": "on"}}]} trailing)", "{\"choices\": [{\"message\""}) {
    EXPECT_EQ(ParseChatReply(body), std::nullopt) << body;
  }
}

TEST(ChatClient, SendsModelAndKeyAndReadsTheContent) {
  ::setenv(kKeyEnv, kKey, 1);
  testing::StubChatServer server;
  ChatClient client(Config(server.base_url()));
  EXPECT_TRUE(client.has_key());
  server.Set({"  on\n", 200, 0, ""});
  const ChatResult r = client.Complete(Hello());
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.content, "  on\n");
  EXPECT_EQ(r.attempts, 1);
  ASSERT_EQ(server.authorizations().size(), 1u);
  EXPECT_EQ(server.authorizations()[0], std::string("Bearer ") + kKey);
  const auto body = nlohmann::json::parse(server.bodies()[0]);
  EXPECT_EQ(body["model"], "stub-model");
  EXPECT_EQ(body["messages"][0]["content"], "hello");
  // Without the variable set, no Authorization header is sent.
  ::unsetenv(kKeyEnv);
  ChatClient keyless(Config(server.base_url()));
  EXPECT_FALSE(keyless.has_key());
  EXPECT_TRUE(keyless.Complete(Hello()).ok);
  EXPECT_EQ(server.authorizations().back(), "");
}

TEST(ChatClient, TimeoutsAndServerErrorsAreRetriedThenReportedWithoutTheKey) {
  ::setenv(kKeyEnv, kKey, 1);
  testing::StubChatServer server;
  ChatClientConfig cfg = Config(server.base_url());
  cfg.timeout_s = 0.3;
  ChatClient client(cfg);
  server.Set({"on", 200, 1500, ""});
  const auto t0 = std::chrono::steady_clock::now();
  ChatResult r = client.Complete(Hello());
  const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.attempts, 2);  // one retry
  EXPECT_NE(r.error.find("Timeout"), std::string::npos) << r.error;
  EXPECT_LT(waited, 1.4);  // two 0.3 s attempts, not the server's 1.5 s
  // A 500 whose body echoes the key: retried, and the key is masked in the error.
  server.Set({"", 500, 0, std::string("{\"error\": \"bad key ") + kKey + "\"}"});
  r = client.Complete(Hello());
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.attempts, 2);
  EXPECT_NE(r.error.find("HTTP 500"), std::string::npos) << r.error;
  EXPECT_EQ(r.error.find(kKey), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("***"), std::string::npos) << r.error;
  // A 401 is not retried; a 200 without choices is a clear error.
  server.Set({"", 401, 0, "{\"error\": \"unauthorised\"}"});
  r = client.Complete(Hello());
  EXPECT_EQ(r.attempts, 1);
  EXPECT_NE(r.error.find("HTTP 401"), std::string::npos);
  server.Set({"", 200, 0, "{\"id\": 1}"});
  r = client.Complete(Hello());
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("no choices[0].message.content"), std::string::npos) << r.error;
  // Nothing listening: a transport error, not a crash.
  ChatClientConfig closed = cfg;
  closed.base_url = "http://127.0.0.1:1";
  closed.retries = 0;
  r = ChatClient(closed).Complete(Hello());
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("failed"), std::string::npos) << r.error;
  ::unsetenv(kKeyEnv);
}

// An error quotes the server's reply; it goes into traces and records (JSON), so it must be
// valid UTF-8 on one line whatever the server sent: a Latin-1 page, a cut through a character.
TEST(ChatClient, ErrorsQuoteTheReplyAsOneLineOfValidUtf8) {
  ::setenv(kKeyEnv, kKey, 1);
  testing::StubChatServer server;
  ChatClientConfig cfg = Config(server.base_url());
  cfg.retries = 0;
  ChatClient client(cfg);
  std::string long_reply(199, 'x');
  long_reply += "\xE2\x82\xAC\xE2\x82\xAC";  // a 3-byte character across the 200-byte cut
  for (const std::string& body : {std::string("<html>caf\xE9\n</html>"), long_reply,
                                  std::string("{\"key\": \"") + kKey + "\"}\n\xFF"}) {
    server.Set({"", 503, 0, body});
    const ChatResult r = client.Complete(Hello());
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(config::FirstInvalidUtf8Line(r.error), 0u) << r.error;
    EXPECT_EQ(r.error.find('\n'), std::string::npos) << r.error;
    EXPECT_EQ(r.error.find(kKey), std::string::npos) << r.error;
  }
  ::unsetenv(kKeyEnv);
}

TEST(ChatClient, RefusesAnIncompleteConfig) {
  ChatClientConfig c;
  EXPECT_THROW(ChatClient{c}, std::invalid_argument);
  c.base_url = "http://127.0.0.1:1";
  EXPECT_THROW(ChatClient{c}, std::invalid_argument);
  c.model = "m";
  c.timeout_s = 0;
  EXPECT_THROW(ChatClient{c}, std::invalid_argument);
}

}  // namespace
}  // namespace tts::endpoint
