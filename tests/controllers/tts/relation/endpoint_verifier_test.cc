#include "controllers/tts/relation/endpoint_verifier.h"

#include <cstdlib>

#include <gtest/gtest.h>

#include "common/config/yaml_config.h"
#include "common/relations/vocabulary.h"
#include "tests/controllers/tts/endpoint/stub_chat_server.h"
#include "tests/controllers/tts/relation/two_block_views.h"

namespace tts::relation {
namespace {

namespace rel = tts::relations;
constexpr const char* kKey = "sk-verifier-SECRET-0815";

EndpointVerifierConfig Config(const std::string& url, double timeout_s) {
  const std::string yaml =
      "model: endpoint_verifier\nendpoint:\n  base_url: " + url +
      "\n  model: stub-vlm\n  api_key_env: TTS_ENDPOINT_VERIFIER_TEST_KEY\n  timeout_s: " + std::to_string(timeout_s) +
      "\n  retries: 1\n  guided_choice: true\n" + "features: {crop_px: 16, margin: 0.1}\nmodelled_call_s: 1.5\n";
  return EndpointVerifierConfigFromYaml(yaml, "endpoint.yaml");
}

VerifierInput RedOnBlue(const VerifierFeatureConfig& f) {
  const auto views = testing::TwoBlockViews();
  const auto instances = testing::PerceiveTwoBlocks(views);
  const LtpInput tokens = BuildLtpInput(views, instances, 0.05, LtpFeatureConfig{});
  return BuildVerifierInput(tokens, tokens.index_of("red_block"), tokens.index_of("blue_block"), views, instances, f);
}

TEST(EndpointVerifier, ParsesOnlyExactAllowedNames) {
  const std::vector<std::string> allowed = {"on", "in", "over", "apart"};
  EXPECT_EQ(ParseRelationReply("on", allowed), "on");
  EXPECT_EQ(ParseRelationReply("  apart\n", allowed), "apart");
  EXPECT_EQ(ParseRelationReply("{\"relation\": \"in\"}", allowed), "in");
  EXPECT_EQ(ParseRelationReply("On", allowed), "");
  EXPECT_EQ(ParseRelationReply("on.", allowed), "");
  EXPECT_EQ(ParseRelationReply("It is on the blue block", allowed), "");
  EXPECT_EQ(ParseRelationReply("grasped", allowed), "");
  EXPECT_EQ(ParseRelationReply("{\"relation\": \"grasped\"}", allowed), "");
  EXPECT_EQ(ParseRelationReply("{\"relation\": \"on\", \"why\": \"x\"}", allowed), "");
  EXPECT_EQ(ParseRelationReply("{\"relation\": ", allowed), "");
  EXPECT_EQ(ParseRelationReply("", allowed), "");
}

TEST(EndpointVerifier, GoodMalformedOutOfSetAndTimeoutRepliesAgainstTheStub) {
  ::setenv("TTS_ENDPOINT_VERIFIER_TEST_KEY", kKey, 1);
  endpoint::testing::StubChatServer server;
  auto verifier = MakeEndpointVerifier(Config(server.base_url(), 0.4));
  EXPECT_EQ(verifier->name(), "endpoint");
  EXPECT_DOUBLE_EQ(verifier->modelled_call_s(), 1.5);
  const VerifierInput pair = RedOnBlue(verifier->features());
  ::testing::internal::CaptureStderr();

  server.Set({"on", 200, 0, ""});
  auto a = verifier->Verify({pair});
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0].code, rel::Code("on")) << a[0].note;
  // The request: the pair, the feasible names as the only answers, four PNG images.
  const auto body = nlohmann::json::parse(server.bodies().back());
  EXPECT_EQ(body["model"], "stub-vlm");
  EXPECT_EQ(body["temperature"], 0);
  const auto& content = body["messages"][0]["content"];
  ASSERT_EQ(content.size(), 5u);
  const std::string text = content[0]["text"];
  EXPECT_NE(text.find("x = red_block and y = blue_block"), std::string::npos) << text;
  EXPECT_NE(text.find("Answer with exactly one of: on, in, over, apart"), std::string::npos) << text;
  for (int k = 1; k <= 4; ++k) {
    const std::string url = content[k]["image_url"]["url"];
    EXPECT_EQ(url.rfind("data:image/png;base64,iVBORw0KGgo", 0), 0u) << url.substr(0, 40);  // PNG magic
  }
  const std::vector<std::string> allowed = {"on", "in", "over", "apart"};
  EXPECT_EQ(body["response_format"]["json_schema"]["schema"]["properties"]["relation"]["enum"], allowed);
  EXPECT_EQ(body["guided_choice"], allowed);
  EXPECT_EQ(server.authorizations().back(), std::string("Bearer ") + kKey);

  server.Set({"{\"relation\": \"apart\"}", 200, 0, ""});
  EXPECT_EQ(verifier->Verify({pair})[0].code, rel::Code("apart"));

  server.Set({"I think the red block is on the blue one.", 200, 0, ""});
  a = verifier->Verify({pair});
  EXPECT_EQ(a[0].code, -1);
  EXPECT_NE(a[0].note.find("reply not one of {on, in, over, apart}"), std::string::npos) << a[0].note;

  server.Set({"grasped", 200, 0, ""});  // a relation of R, but not feasible for two objects
  a = verifier->Verify({pair});
  EXPECT_EQ(a[0].code, -1);

  server.Set({std::string("leaked ") + kKey, 200, 0, ""});  // a reply echoing the key
  a = verifier->Verify({pair});
  EXPECT_EQ(a[0].code, -1);
  EXPECT_EQ(a[0].note.find(kKey), std::string::npos) << a[0].note;

  server.Set({"on", 200, 1500, ""});  // slower than the 0.4 s timeout, twice
  a = verifier->Verify({pair, pair});
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[0].code, -1);
  EXPECT_NE(a[0].note.find("Timeout"), std::string::npos) << a[0].note;

  server.Set({"", 200, 0, "not json"});
  EXPECT_EQ(verifier->Verify({pair})[0].code, -1);

  const std::string log = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(log.find("endpoint verifier: (red_block, blue_block)"), std::string::npos) << log;
  EXPECT_NE(log.find("not confirmed"), std::string::npos) << log;
  EXPECT_EQ(log.find(kKey), std::string::npos) << log;
  ::unsetenv("TTS_ENDPOINT_VERIFIER_TEST_KEY");
}

TEST(EndpointVerifier, ConfigNamesTheMissingOrBadKey) {
  auto fails_with = [](const std::string& yaml, const std::string& needle) {
    try {
      EndpointVerifierConfigFromYaml(yaml, "ev.yaml");
      ADD_FAILURE() << "accepted: " << yaml;
    } catch (const config::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("ev.yaml"), std::string::npos) << e.what();
    }
  };
  fails_with("model: endpoint_verifier\n", "endpoint");
  fails_with("endpoint: {model: m}\n", "base_url");
  fails_with("endpoint: {base_url: ftp://x, model: m}\n", "base_url");
  fails_with("endpoint: {base_url: http://127.0.0.1:1, model: m, timeout_s: 0}\n", "timeout_s");
  // The key itself never goes into a config: only the name of its environment variable.
  fails_with("endpoint: {base_url: http://127.0.0.1:1, model: m, api_key: sk-1}\n", "api_key");
}

}  // namespace
}  // namespace tts::relation
