#include "controllers/tts/relation/ltp_model.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "common/relations/vocabulary.h"
#include "tests/controllers/tts/relation/synthetic_ltp.h"

namespace tts::relation {
namespace {

namespace fs = std::filesystem;
using testing::SyntheticExamples;
using testing::TinyConfig;

fs::path TempDir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("tts_ltp_model_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  return p;
}

TEST(Ltp, LogitsHaveOneRowPerOrderedPairAndInfeasibleRelationsMasked) {
  auto ltp = LtpPredictor::Create(TinyConfig(8, 1), 1);
  const auto ex = SyntheticExamples(1, 8, 1)[0];
  const auto logits = ltp->Logits(ex.input);
  const int n = ex.input.size(), R = static_cast<int>(relations::Vocabulary().size());
  ASSERT_EQ(logits.size(), static_cast<size_t>(n * n * R));
  int feasible = 0;
  for (size_t k = 0; k < logits.size(); ++k) {
    if (ex.input.feasible[k]) {
      ++feasible;
      EXPECT_GT(logits[k], -1e6f);
    } else {
      EXPECT_EQ(logits[k], kInfeasibleLogit);
    }
  }
  // (a,b), (b,a): 4 object-object relations each; (gripper,a), (gripper,b): 3 each.
  EXPECT_EQ(feasible, 4 + 4 + 3 + 3);
  // A model of 8 px crops refuses 16 px ones.
  EXPECT_THROW(ltp->Logits(SyntheticExamples(1, 16, 1)[0].input), std::invalid_argument);
  EXPECT_TRUE(ltp->Logits(LtpInput{}).empty());
}

TEST(Ltp, TrainsDeterministicallyAndLearnsTheSyntheticRule) {
  const auto train = SyntheticExamples(160, 8, 2), val = SyntheticExamples(40, 8, 3);
  const auto a = TempDir("a"), b = TempDir("b");
  const auto ra = TrainLtp(TinyConfig(8, 12), train, val, "test", a.string());
  const auto rb = TrainLtp(TinyConfig(8, 12), train, val, "test", b.string());
  EXPECT_EQ(ra.steps, 12 * 20);
  EXPECT_EQ(ra.val_accuracy, rb.val_accuracy);
  EXPECT_GT(ra.val_accuracy, 0.8);  // chance is ~0.5 on both pairs
  auto la = LtpPredictor::Load((a / "ltp.pt").string());
  auto lb = LtpPredictor::Load((b / "ltp.pt").string());
  EXPECT_EQ(la->Logits(val[0].input), lb->Logits(val[0].input));
  EXPECT_EQ(la->meta().data_hash, HashExamples(train, val));
  EXPECT_EQ(la->meta().commit, "test");
  EXPECT_EQ(la->meta().step, 12 * 20);
  EXPECT_TRUE(fs::exists(a / "curves.csv"));
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST(Ltp, MismatchedCheckpointsAreRefused) {
  const auto dir = TempDir("mismatch");
  const auto train = SyntheticExamples(16, 8, 2);
  TrainLtp(TinyConfig(8, 1), train, train, "test", dir.string());
  const std::string path = (dir / "ltp.pt").string();
  LtpFeatureConfig other;
  other.crop_px = 16;
  try {
    LtpPredictor::Load(path, &other);
    FAIL() << "a checkpoint of 8 px crops loaded as 16 px";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": checkpoint input_shape"), std::string::npos) << e.what();
  }
  // Resuming into the same directory with another config, or on other data, is refused.
  EXPECT_THROW(TrainLtp(TinyConfig(8, 2), train, train, "test", dir.string()), std::runtime_error);
  EXPECT_THROW(TrainLtp(TinyConfig(8, 1), SyntheticExamples(16, 8, 9), train, "test", dir.string()),
               std::runtime_error);
  // Not a checkpoint at all.
  const std::string junk = (dir / "junk.pt").string();
  { std::ofstream(junk) << "not a checkpoint"; }
  EXPECT_THROW(LtpPredictor::Load(junk), std::runtime_error);
  EXPECT_THROW(LtpPredictor::Load((dir / "absent.pt").string()), std::runtime_error);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tts::relation
