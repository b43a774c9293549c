#pragma once
// A tiny policy config (32 px views, width 16, one layer, chunk 2 or a waypoint, a small track prior) and
// random examples of its sizes: inputs for policy model tests.

#include <random>
#include <string>
#include <vector>

#include "controllers/tts/policy/policy_config.h"
#include "controllers/tts/policy/policy_model.h"

namespace tts::policy::testing {

// `variant` true: the other network options (a waypoint output with reference frames, the
// object token, a mean-pooled image token).
inline PolicyConfig TinyPolicyConfig(int epochs, int batch_size, bool variant = false) {
  const std::string yaml =
      "model: policy\n"
      "network: {image_px: 32, width: 16, layers: 1, heads: 2, feedforward: 32, dropout: 0,\n"
      "          track_prior: true, track_points: 4, track_horizon: 3, " +
      std::string(variant ? "output: waypoint, reference_frames: true, object_estimates: true, image_pool: mean"
                          : "chunk: 2, reference_frames: false") +
      "}\n"
      "training: {epochs: " +
      std::to_string(epochs) + ", batch_size: " + std::to_string(batch_size) +
      ", learning_rate: 0.003, threads: 1, checkpoint_every: 1000, log_every: 1000}\n";
  return PolicyConfigFromYaml(yaml, "tiny policy");
}

inline std::vector<PolicyExample> SyntheticPolicyExamples(const PolicyConfig& cfg, int n, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1, 1);
  const auto& net = cfg.network;
  std::vector<PolicyExample> out(n);
  for (int e = 0; e < n; ++e) {
    PolicyInput& in = out[e].input;
    in.image_px = net.image_px;
    in.images.resize(static_cast<size_t>(kNumViews) * net.image_px * net.image_px * kImageChannels);
    for (auto& p : in.images) p = static_cast<uint8_t>(rng() % 256);
    in.proprio.resize(kProprioSize);
    for (auto& p : in.proprio) p = u(rng);
    in.subgoal.resize(SubgoalSize());
    for (auto& p : in.subgoal) p = u(rng);
    in.objects.resize(2 * kObjectFeatures);
    for (auto& p : in.objects) p = u(rng);
    in.objects[0] = in.objects[kObjectFeatures] = 1.0f;  // both seen
    in.track.resize(static_cast<size_t>(kNumViews) * net.track_points * net.track_horizon * kTrackChannels);
    for (auto& p : in.track) p = u(rng);
    out[e].target.resize(static_cast<size_t>(net.chunk) * StepSize(net));
    for (auto& p : out[e].target) p = 0.5f * u(rng);
    if (net.output == "anchored") out[e].target[0] = static_cast<float>(rng() % kNumAnchors);
    out[e].demo = e;
  }
  return out;
}

}  // namespace tts::policy::testing
