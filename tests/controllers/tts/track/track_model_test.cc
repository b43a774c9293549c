#include "controllers/tts/track/track_model.h"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <random>

#include <gtest/gtest.h>

#include "common/relations/vocabulary.h"

namespace tts::track {
namespace {

namespace fs = std::filesystem;

fs::path TempDir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("tts_track_model_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  return p;
}

constexpr int kPx = 32, kH = 4, kQ = 8;

TrackConfig TinyConfig(int epochs, Conditioning cond = Conditioning::kTriplet, int width = 32) {
  std::string yaml =
      "model: track\nnetwork: {image_px: 32, patch_px: 8, width: " + std::to_string(width) +
      ", layers: 1, heads: 2, feedforward: 64, horizon: 4, max_points: 8, conditioning: " + ToString(cond) +
      "}\naux: {reconstruction_weight: 0.1, relation_weight: 0.1}\n"
      "training: {epochs: " +
      std::to_string(epochs) + ", batch_size: 8, learning_rate: 0.003, seed: 3, checkpoint_every: 50}\n";
  return TrackConfigFromYaml(yaml, "tiny.yaml");
}

// Synthetic examples: a bright square (x) and a dark square (y) on a grey image; the points on
// x move by a velocity set by r' (on: up, in: right, over: down-left), those on y stay.
std::vector<TrackExample> Synthetic(int n, uint64_t seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> pos(6, 20), rel(0, 2);
  const int rels[3] = {relations::Code("on"), relations::Code("in"), relations::Code("over")};
  const float vel[3][2] = {{0, -1.5f}, {1.5f, 0}, {-1, 1}};
  std::vector<TrackExample> out;
  for (int e = 0; e < n; ++e) {
    TrackExample ex;
    ex.demo = e;
    const int r = rel(rng);
    ex.input.relation_from = relations::Code("apart");
    ex.input.relation_to = rels[r];
    for (int v = 0; v < kNumViews; ++v) {
      auto& in = ex.input.views[v];
      in.rgb.assign(kPx * kPx * 3, 128);
      in.mask_x.assign(kPx * kPx, 0);
      in.mask_y.assign(kPx * kPx, 0);
      const int xu = pos(rng), xv = pos(rng), yu = pos(rng), yv = pos(rng);
      for (int dv = 0; dv < 6; ++dv) {
        for (int du = 0; du < 6; ++du) {
          const int ix = (xv + dv) * kPx + xu + du, iy = (yv + dv) * kPx + yu + du;
          in.mask_x[ix] = 1;
          in.mask_y[iy] = 1;
          for (int c = 0; c < 3; ++c) {
            in.rgb[ix * 3 + c] = 250;
            in.rgb[iy * 3 + c] = 10;
          }
        }
      }
      auto& t = ex.targets[v];
      for (int q = 0; q < kQ; ++q) {
        const int role = q < kQ / 2 ? 0 : 1;
        const float u = (role == 0 ? xu : yu) + 1.5f + 3 * (q % 2), w = (role == 0 ? xv : yv) + 1.5f + 3 * (q / 2 % 2);
        in.uv.push_back(u);
        in.uv.push_back(w);
        in.role.push_back(static_cast<int8_t>(role));
        in.present.push_back(1);
        for (int k = 1; k <= kH; ++k) {
          t.uv.push_back(u + (role == 0 ? vel[r][0] * k : 0.0f));
          t.uv.push_back(w + (role == 0 ? vel[r][1] * k : 0.0f));
          t.visible.push_back(1);
          t.valid.push_back(1);
        }
      }
      ex.prev_uv[v].assign(2 * kQ, 0.0f);
      ex.prev_valid[v].assign(kQ, 0);
    }
    out.push_back(std::move(ex));
  }
  return out;
}

double Ade(TrackPredictor& p, const std::vector<TrackExample>& set, bool zero_motion = false) {
  double sum = 0;
  int n = 0;
  for (const auto& ex : set) {
    const auto out = p.Predict(ex.input);
    for (int v = 0; v < kNumViews; ++v) {
      for (int q = 0; q < kQ; ++q) {
        for (int k = 0; k < kH; ++k) {
          const size_t d = static_cast<size_t>(q) * kH + k;
          const float pu = zero_motion ? ex.input.views[v].uv[2 * q] : out.views[v].uv[2 * d];
          const float pv = zero_motion ? ex.input.views[v].uv[2 * q + 1] : out.views[v].uv[2 * d + 1];
          sum += std::hypot(pu - ex.targets[v].uv[2 * d], pv - ex.targets[v].uv[2 * d + 1]);
          ++n;
        }
      }
    }
  }
  return sum / n;
}

TEST(TrackModel, OutputsOnePositionAndVisibilityPerPointAndStepInBothViews) {
  auto p = TrackPredictor::Create(TinyConfig(1), 1);
  auto ex = Synthetic(1, 1)[0];
  ex.input.views[1].uv.resize(2 * 3);
  ex.input.views[1].role.resize(3);
  ex.input.views[1].present.resize(3);
  const auto out = p->Predict(ex.input);
  EXPECT_EQ(out.views[0].points, kQ);
  EXPECT_EQ(out.views[0].horizon, kH);
  EXPECT_EQ(out.views[0].uv.size(), static_cast<size_t>(kQ * kH * 2));
  EXPECT_EQ(out.views[0].visible.size(), static_cast<size_t>(kQ * kH));
  EXPECT_EQ(out.views[1].points, 3);
  EXPECT_EQ(out.views[1].uv.size(), static_cast<size_t>(3 * kH * 2));
  for (float v : out.views[0].visible) {
    EXPECT_GE(v, 0.0f);
    EXPECT_LE(v, 1.0f);
  }
  // Wrong sizes are refused, naming the view.
  auto bad = ex.input;
  bad.views[0].rgb.resize(10);
  EXPECT_THROW(p->Predict(bad), std::invalid_argument);
  bad = ex.input;
  auto add_point = [&bad] {
    bad.views[1].uv.insert(bad.views[1].uv.end(), {1, 1});
    bad.views[1].role.push_back(0);
    bad.views[1].present.push_back(1);
  };
  while (bad.views[1].points() < kQ) add_point();
  EXPECT_NO_THROW(p->Predict(bad));  // max_points (8) is fine, 9 is refused
  add_point();
  EXPECT_THROW(p->Predict(bad), std::invalid_argument);
}

TEST(TrackModel, AbsentPointsDoNotChangeTheOthers) {
  auto p = TrackPredictor::Create(TinyConfig(1), 2);
  auto ex = Synthetic(1, 2)[0];
  ex.input.views[0].present[3] = 0;
  const auto a = p->Predict(ex.input);
  ex.input.views[0].uv[6] = 1.0f;  // move the absent point far away
  ex.input.views[0].uv[7] = 30.0f;
  ex.input.views[0].role[3] = 1;
  const auto b = p->Predict(ex.input);
  for (int q = 0; q < kQ; ++q) {
    if (q == 3) continue;
    for (int k = 0; k < kH * 2; ++k) EXPECT_NEAR(a.views[0].uv[q * kH * 2 + k], b.views[0].uv[q * kH * 2 + k], 1e-4);
  }
  // ... while moving a present one does.
  ex.input.views[0].uv[0] += 5;
  const auto c = p->Predict(ex.input);
  EXPECT_NE(c.views[0].uv[0], b.views[0].uv[0]);
}

TEST(TrackModel, InferenceIsDeterministic) {
  auto p = TrackPredictor::Create(TinyConfig(1), 5);
  auto q = TrackPredictor::Create(TinyConfig(1), 5);
  const auto ex = Synthetic(2, 3);
  const auto a = p->Predict(ex[0].input), b = p->Predict(ex[0].input), c = q->Predict(ex[0].input);
  for (int v = 0; v < kNumViews; ++v) {
    EXPECT_EQ(a.views[v].uv, b.views[v].uv);
    EXPECT_EQ(a.views[v].uv, c.views[v].uv);
    EXPECT_EQ(a.views[v].visible, c.views[v].visible);
  }
  // A batch gives each input what it gets alone (up to float summation order).
  const auto batch = p->PredictBatch({&ex[1].input, &ex[0].input});
  for (size_t k = 0; k < a.views[0].uv.size(); ++k) EXPECT_NEAR(batch[1].views[0].uv[k], a.views[0].uv[k], 1e-3);
}

TEST(TrackModel, OverfitsATinySyntheticSetAndRefusesMismatchedCheckpoints) {
  const auto train = Synthetic(16, 7);
  const auto dir = TempDir("overfit");
  const auto r = TrainTrack(TinyConfig(250), train, train, "test", dir.string());
  EXPECT_EQ(r.steps, 250 * 2);
  auto p = TrackPredictor::Load((dir / "track.pt").string());
  const double zero = Ade(*p, train, true), ade = Ade(*p, train);
  EXPECT_GT(zero, 1.5);
  EXPECT_LT(ade, 0.15 * zero) << "zero motion " << zero;
  EXPECT_EQ(p->meta().data_hash, HashTrackExamples(train, train));
  // Another width, or the language model, is refused naming the file.
  const auto wide = TinyConfig(1, Conditioning::kTriplet, 64);
  try {
    TrackPredictor::Load((dir / "track.pt").string(), &wide);
    ADD_FAILURE() << "a checkpoint of width 32 loaded as width 64";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("track.pt"), std::string::npos) << e.what();
  }
  const auto lang = TinyConfig(1, Conditioning::kLanguage);
  EXPECT_THROW(TrackPredictor::Load((dir / "track.pt").string(), &lang), std::runtime_error);
  // Resuming into the same directory with another config is refused too.
  EXPECT_THROW(TrainTrack(wide, train, train, "test", dir.string()), std::runtime_error);
  fs::remove_all(dir);
}

TEST(TrackModel, LanguageModelReadsTheInstruction) {
  auto p = TrackPredictor::Create(TinyConfig(1, Conditioning::kLanguage), 4);
  auto ex = Synthetic(1, 4)[0];
  ex.input.instruction = "stack the blocks from bottom to top: red block, blue block";
  const auto a = p->Predict(ex.input);
  ex.input.instruction = "put the corn in the bowl";
  const auto b = p->Predict(ex.input);
  EXPECT_NE(a.views[0].uv, b.views[0].uv);
  // ... and not the relation change.
  ex.input.relation_to = relations::Code("in");
  const auto c = p->Predict(ex.input);
  EXPECT_EQ(b.views[0].uv, c.views[0].uv);
  const auto bag = BagOfWords("Put the corn, the CORN!", 64);
  float total = 0;
  for (float x : bag) total += x;
  EXPECT_EQ(total, 5.0f);
}

TEST(TrackConfig, RefusesBadValuesNamingTheKey) {
  EXPECT_THROW(TrackConfigFromYaml("network: {patch_px: 7}", "c.yaml"), config::ConfigError);
  EXPECT_THROW(TrackConfigFromYaml("network: {conditioning: words}", "c.yaml"), config::ConfigError);
  EXPECT_THROW(TrackConfigFromYaml("data: {source: flow}", "c.yaml"), config::ConfigError);
  EXPECT_THROW(TrackConfigFromYaml("netwrok: {}", "c.yaml"), config::ConfigError);
  try {
    TrackConfigFromYaml("aux: {patch_mask_ratio: 1.5}", "c.yaml");
    ADD_FAILURE();
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("patch_mask_ratio"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tts::track
