#pragma once
// Small synthetic LTP examples whose labels follow from their geometry, for the model tests.

#include <random>

#include "common/relations/vocabulary.h"
#include "controllers/tts/relation/ltp_model.h"

namespace tts::relation::testing {

inline LtpInput SyntheticInput(std::mt19937& rng, int crop_px) {
  std::uniform_real_distribution<float> u(-1, 1);
  LtpInput in;
  in.crop_px = crop_px;
  in.labels = {"a", "b", "gripper"};
  for (const auto& l : in.labels) in.kinds.push_back(static_cast<int>(KindOfLabel(l)));
  in.crops.resize(3 * kNumViews * kCropChannels * crop_px * crop_px);
  for (auto& c : in.crops) c = 0.5f + 0.5f * u(rng);
  in.geometry.resize(3 * kNumViews * kGeometrySize);
  for (auto& g : in.geometry) g = u(rng);
  in.feasible = FeasibilityMask(in.labels);
  return in;
}

// (a, b): on if a's centroid (view 0) is above b's, else apart; (gripper, a): grasped if the
// gripper's x is positive, else not_grasped.
inline std::vector<LtpExample> SyntheticExamples(int count, int crop_px, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<LtpExample> out;
  for (int k = 0; k < count; ++k) {
    LtpExample e;
    e.input = SyntheticInput(rng, crop_px);
    e.demo = k / 10;
    const float* g = e.input.geometry.data();
    auto geo = [&](int i, int f) { return g[(i * kNumViews) * kGeometrySize + f]; };
    e.labels.push_back({0, 1, relations::Code(geo(0, 12) > geo(1, 12) ? "on" : "apart")});
    e.labels.push_back({2, 0, relations::Code(geo(2, 10) > 0 ? "grasped" : "not_grasped")});
    out.push_back(std::move(e));
  }
  return out;
}

inline LtpConfig TinyConfig(int crop_px, int epochs) {
  const std::string yaml = "model: ltp\nfeatures: {crop_px: " + std::to_string(crop_px) +
                           "}\nnetwork: {width: 16, layers: 1, heads: 2, feedforward: 32, cnn_channels: 8}\n"
                           "training: {epochs: " +
                           std::to_string(epochs) +
                           ", batch_size: 8, learning_rate: 0.003, seed: 3, threads: 1, checkpoint_every: 4, "
                           "log_every: 2}\n";
  return LtpConfigFromYaml(yaml, "tiny.yaml");
}

}  // namespace tts::relation::testing
