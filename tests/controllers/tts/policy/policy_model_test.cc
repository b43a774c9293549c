// The Action Policy network: outputs of the chunk's size, training lowers the loss on a batch it
// can fit, and a saved policy loads back to the same outputs; a config that does not fit is
// refused naming the key.

#include <filesystem>
#include <random>

#include <unistd.h>

#include <gtest/gtest.h>

#include "common/config/yaml_config.h"
#include "controllers/tts/policy/policy_model.h"
#include "tests/controllers/tts/policy/synthetic_policy.h"

namespace tts::policy {
namespace {

namespace fs = std::filesystem;
using testing::SyntheticPolicyExamples;
using testing::TinyPolicyConfig;

TEST(PolicyModel, PredictsAChunkAndLoadsBackTheSame) {
  const PolicyConfig cfg = TinyPolicyConfig(3, 2);
  const auto examples = SyntheticPolicyExamples(cfg, 6, 7);
  const fs::path dir = fs::temp_directory_path() / ("tts_policy_model_test_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const PolicyTrainResult r = TrainPolicy(cfg, examples, {examples[0]}, HashPolicyExamples(examples, {}), "test",
                                          dir.string());
  EXPECT_EQ(r.steps, 3 * 3);  // 3 epochs of 6 examples in batches of 2
  auto policy = ActionPolicy::Load((dir / "policy.pt").string());
  const std::vector<float> out = policy->Predict(examples[1].input);
  ASSERT_EQ(out.size(), static_cast<size_t>(cfg.network.chunk) * kActionSize);
  auto again = ActionPolicy::Load((dir / "policy.pt").string());
  EXPECT_EQ(again->Predict(examples[1].input), out);
  EXPECT_GT(policy->num_parameters(), 1000);
  // A track prior of the wrong size is refused.
  PolicyInput bad = examples[1].input;
  bad.track.pop_back();
  EXPECT_THROW(policy->Predict(bad), std::invalid_argument);
  // Not a policy checkpoint.
  EXPECT_THROW(ActionPolicy::Load((dir / "curves.csv").string()), std::runtime_error);
  fs::remove_all(dir);
}

TEST(PolicyModel, TrainingFitsASmallSetInBothNetworkVariants) {
  for (const bool variant : {false, true}) {
    const PolicyConfig cfg = TinyPolicyConfig(40, 4, variant);
    const auto examples = SyntheticPolicyExamples(cfg, 4, 3);
    const fs::path dir = fs::temp_directory_path() / ("tts_policy_fit_test_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    auto fresh = ActionPolicy::Create(cfg, 1);
    auto error = [&](ActionPolicy& p) {
      double e = 0;
      for (const auto& ex : examples) {
        const auto out = p.Predict(ex.input);
        for (size_t i = 0; i < out.size(); ++i) e += (out[i] - ex.target[i]) * (out[i] - ex.target[i]);
      }
      return e;
    };
    TrainPolicy(cfg, examples, {}, "h", "test", dir.string());
    auto trained = ActionPolicy::Load((dir / "policy.pt").string());
    EXPECT_LT(error(*trained), 0.5 * error(*fresh)) << "variant " << variant;
    fs::remove_all(dir);
  }
}

// output: anchored: the class comes out as the index it was trained on, the rest as its label;
// with grip classes too (classes 0-4).
TEST(PolicyModel, TrainingFitsAnchoredLabels) {
  for (const bool grip : {false, true}) {
    const PolicyConfig cfg = PolicyConfigFromYaml(
        "network: {image_px: 32, width: 16, layers: 1, heads: 2, feedforward: 32, dropout: 0, track_prior: false,\n"
        "          output: anchored, object_estimates: true, image_pool: mean, grip_classes: " +
            std::string(grip ? "true" : "false") +
            "}\n"
            "training: {epochs: 60, batch_size: 3, learning_rate: 0.003, threads: 1, checkpoint_every: 1000, log_every: "
            "1000}\n",
        "tiny anchored policy");
    auto examples = SyntheticPolicyExamples(cfg, 3, 5);
    ASSERT_EQ(examples[0].target.size(), static_cast<size_t>(kAnchoredSize));
    const int classes[2][3] = {{0, 1, 2}, {1, 3, 4}};  // one of each anchor; x on the way, x and y acting
    for (int e = 0; e < 3; ++e) examples[e].target[0] = static_cast<float>(classes[grip][e]);
    const fs::path dir = fs::temp_directory_path() / ("tts_policy_anchored_test_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    TrainPolicy(cfg, examples, {examples[0]}, "h", "test", dir.string());
    auto trained = ActionPolicy::Load((dir / "policy.pt").string());
    for (const auto& ex : examples) {
      const auto out = trained->Predict(ex.input);
      ASSERT_EQ(out.size(), static_cast<size_t>(kAnchoredSize));
      EXPECT_EQ(out[0], ex.target[0]) << "grip classes " << grip;
      for (int i = 1; i < kAnchoredSize; ++i) EXPECT_NEAR(out[i], ex.target[i], 0.15) << i;
    }
    // x not perceived: never a class of its anchor.
    PolicyInput unseen = examples[1].input;
    unseen.objects[0] = 0;
    EXPECT_NE(AnchorOfClass(static_cast<int>(trained->Predict(unseen)[0])), kAnchorX);
    // anchors_allowed (the controller's phase mask) leaves out x and y: the TCP; none allowed: no mask.
    PolicyInput masked = examples[1].input;
    masked.anchors_allowed = {true, false, false};
    EXPECT_EQ(AnchorOfClass(static_cast<int>(trained->Predict(masked)[0])), kAnchorTcp);
    masked.anchors_allowed = {false, false, false};
    EXPECT_EQ(trained->Predict(masked)[0], examples[1].target[0]);
    masked.anchors_allowed = {true, false};
    EXPECT_THROW(trained->Predict(masked), std::invalid_argument);
    fs::remove_all(dir);
  }
}

TEST(PolicyConfig, RefusesWhatDoesNotFit) {
  auto error = [](const std::string& yaml) {
    try {
      PolicyConfigFromYaml(yaml, "p.yaml");
    } catch (const config::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("network: {heads: 3}").find("heads"), std::string::npos);
  EXPECT_NE(error("network: {chunk: 0}").find("chunk"), std::string::npos);
  EXPECT_NE(error("network: {track_points: 7}").find("track_points"), std::string::npos);
  EXPECT_NE(error("data: {labels: true_labels}").find("labels"), std::string::npos);
  EXPECT_NE(error("network: {image_pool: max}").find("image_pool"), std::string::npos);
  EXPECT_NE(error("network: {output: pose}").find("output"), std::string::npos);
  EXPECT_NE(error("network: {output: waypoint, chunk: 8}").find("chunk"), std::string::npos);
  EXPECT_EQ(PolicyConfigFromYaml("network: {output: waypoint}", "p.yaml").network.chunk, 1);
  EXPECT_NE(error("network: {output: anchored}").find("object_estimates"), std::string::npos);
  EXPECT_NE(error("network: {output: anchored, object_estimates: true, reference_frames: true}").find("reference_frames"),
            std::string::npos);
  EXPECT_NE(error("network: {grip_classes: true}").find("grip_classes"), std::string::npos);
  EXPECT_NE(error("network: {object_estimates: true, y_estimate: wrist}").find("y_estimate"), std::string::npos);
  EXPECT_NE(error("network: {y_estimate: third_person}").find("object_estimates"), std::string::npos);
  EXPECT_EQ(PolicyConfigFromYaml("network: {object_estimates: true, y_estimate: third_person}", "p.yaml").network.y_estimate,
            "third_person");
  EXPECT_NE(PolicyInputShape(PolicyConfigFromYaml("network: {object_estimates: true, y_estimate: third_person}", "p.yaml").network),
            PolicyInputShape(PolicyConfigFromYaml("network: {object_estimates: true}", "p.yaml").network));
  EXPECT_NE(error("data: {anchor_radius_m: 0}").find("anchor_radius_m"), std::string::npos);
  EXPECT_NE(error("network: {colour: 1}").find("colour"), std::string::npos);
  EXPECT_NE(error("model: track").find("'policy'"), std::string::npos);
  EXPECT_EQ(error("model: policy"), "");
}

}  // namespace
}  // namespace tts::policy
