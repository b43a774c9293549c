#include "controllers/tts/relation/verifier_model.h"

#include <unistd.h>

#include <filesystem>
#include <random>

#include <gtest/gtest.h>

#include "common/relations/vocabulary.h"
#include "controllers/tts/relation/ltp_model.h"
#include "tests/controllers/tts/relation/synthetic_ltp.h"

namespace tts::relation {
namespace {

namespace fs = std::filesystem;
namespace rel = tts::relations;

fs::path TempDir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("tts_verifier_model_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  return p;
}

VerifierConfig TinyVerifierConfig(int crop_px, int epochs) {
  const std::string yaml = "model: verifier\nfeatures: {crop_px: " + std::to_string(crop_px) +
                           "}\nnetwork: {channels: 4, hidden: 16, dropout: 0}\n"
                           "training: {epochs: " +
                           std::to_string(epochs) +
                           ", batch_size: 8, learning_rate: 0.003, seed: 3, threads: 1, checkpoint_every: 4, "
                           "log_every: 2}\nmodelled_call_s: 0.5\n";
  return VerifierConfigFromYaml(yaml, "tiny_verifier.yaml");
}

// Object-object pairs whose relation shows only in the crop: "on" when x's mask (channel 3) lies
// in the top half of view 0, else "apart". Geometry is noise, so the rule must be seen.
std::vector<VerifierExample> SyntheticPairs(int count, int crop_px, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1, 1);
  std::uniform_int_distribution<int> coin(0, 1);
  const std::vector<std::string> labels = {"a", "b"};
  const auto feasible = FeasibilityMask(labels);
  const size_t R = rel::Vocabulary().size();
  std::vector<VerifierExample> out;
  for (int k = 0; k < count; ++k) {
    VerifierExample e;
    VerifierInput& in = e.input;
    in.crop_px = crop_px;
    in.subject = "a";
    in.object = "b";
    in.subject_kind = in.object_kind = static_cast<int>(InstanceKind::kObject);
    in.feasible.assign(feasible.begin() + R, feasible.begin() + 2 * R);  // pair (0, 1)
    in.geometry.resize(2 * kNumViews * kGeometrySize);
    for (auto& g : in.geometry) g = u(rng);
    const size_t plane = static_cast<size_t>(crop_px) * crop_px;
    in.crops.assign(kNumViews * kVerifierChannels * plane, 0);
    const bool top = coin(rng) == 1;
    for (int y = 0; y < crop_px; ++y) {
      for (int x = 0; x < crop_px; ++x) {
        const bool in_x = (top ? y < crop_px / 2 : y >= crop_px / 2) && x < crop_px / 2;
        const bool in_y = !in_x && x >= crop_px / 2;
        in.crops[3 * plane + y * crop_px + x] = in_x ? 255 : 0;
        in.crops[4 * plane + y * crop_px + x] = in_y ? 255 : 0;
      }
    }
    e.code = rel::Code(top ? "on" : "apart");
    e.demo = k / 10;
    out.push_back(std::move(e));
  }
  return out;
}

TEST(Verifier, AnswersOnlyFeasibleRelationsAndRefusesOtherCropSizes) {
  auto v = LearnedVerifier::Create(TinyVerifierConfig(16, 1), 1);
  EXPECT_EQ(v->name(), "learned");
  EXPECT_DOUBLE_EQ(v->modelled_call_s(), 0.5);
  const auto pairs = SyntheticPairs(4, 16, 1);
  std::vector<VerifierInput> inputs;
  for (const auto& p : pairs) inputs.push_back(p.input);
  const auto logits = v->Logits(inputs);
  ASSERT_EQ(logits.size(), 4u);
  for (size_t e = 0; e < logits.size(); ++e) {
    for (size_t r = 0; r < logits[e].size(); ++r) {
      if (inputs[e].feasible[r]) {
        EXPECT_GT(logits[e][r], -1e6f);
      } else {
        EXPECT_EQ(logits[e][r], kInfeasibleLogit);
      }
    }
  }
  for (const auto& a : v->Verify(inputs)) {
    ASSERT_GE(a.code, 0);
    EXPECT_TRUE(inputs[0].feasible[a.code]);
  }
  EXPECT_THROW(v->Logits({SyntheticPairs(1, 32, 1)[0].input}), std::invalid_argument);
  EXPECT_TRUE(v->Verify({}).empty());
  v->set_modelled_call_s(3.0);
  EXPECT_DOUBLE_EQ(v->modelled_call_s(), 3.0);
}

TEST(Verifier, TrainsDeterministicallyAndLearnsWhatOnlyTheCropShows) {
  const auto train = SyntheticPairs(160, 16, 2), val = SyntheticPairs(40, 16, 3);
  const auto a = TempDir("a"), b = TempDir("b");
  const auto ra = TrainVerifier(TinyVerifierConfig(16, 6), train, val, "test", a.string());
  const auto rb = TrainVerifier(TinyVerifierConfig(16, 6), train, val, "test", b.string());
  EXPECT_EQ(ra.steps, 6 * 20);
  EXPECT_EQ(ra.val_accuracy, rb.val_accuracy);
  EXPECT_GT(ra.val_accuracy, 0.9);  // chance is ~0.5
  auto la = LearnedVerifier::Load((a / "verifier.pt").string());
  auto lb = LearnedVerifier::Load((b / "verifier.pt").string());
  EXPECT_EQ(la->Logits({val[0].input}), lb->Logits({val[0].input}));
  EXPECT_EQ(la->meta().data_hash, HashVerifierExamples(train, val));
  EXPECT_EQ(la->meta().model, "verifier");
  EXPECT_DOUBLE_EQ(la->modelled_call_s(), 0.5);  // from the stored config
  EXPECT_TRUE(fs::exists(a / "curves.csv"));
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST(Verifier, MismatchedCheckpointsAndConfigsAreRefused) {
  const auto dir = TempDir("mismatch");
  const auto train = SyntheticPairs(16, 16, 2);
  TrainVerifier(TinyVerifierConfig(16, 1), train, train, "test", dir.string());
  const std::string path = (dir / "verifier.pt").string();
  VerifierFeatureConfig other;
  other.crop_px = 32;
  try {
    LearnedVerifier::Load(path, &other);
    FAIL() << "a checkpoint of 16 px crops loaded as 32 px";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": checkpoint input_shape"), std::string::npos) << e.what();
  }
  // An LTP checkpoint is not a verifier, and the reverse.
  const auto ltp_dir = TempDir("ltp");
  TrainLtp(testing::TinyConfig(8, 1), testing::SyntheticExamples(8, 8, 1), {}, "test", ltp_dir.string());
  try {
    LearnedVerifier::Load((ltp_dir / "ltp.pt").string());
    FAIL() << "an LTP checkpoint loaded as a verifier";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("checkpoint is of model 'ltp', expected 'verifier'"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(LtpPredictor::Load(path), std::runtime_error);
  // Configs: wrong model, crop size, unknown key, negative latency.
  EXPECT_THROW(VerifierConfigFromYaml("model: ltp\n", "x.yaml"), config::ConfigError);
  EXPECT_THROW(VerifierConfigFromYaml("features: {crop_px: 20}\n", "x.yaml"), config::ConfigError);
  EXPECT_THROW(VerifierConfigFromYaml("network: {width: 3}\n", "x.yaml"), config::ConfigError);
  EXPECT_THROW(VerifierConfigFromYaml("modelled_call_s: -1\n", "x.yaml"), config::ConfigError);
  try {
    VerifierConfigFromYaml("features: {crop_px: 20}\n", "x.yaml");
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("x.yaml"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("crop_px"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
  fs::remove_all(ltp_dir);
}

}  // namespace
}  // namespace tts::relation
