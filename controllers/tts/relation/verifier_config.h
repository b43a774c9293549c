#pragma once
// The learned verifier's config: input features, network sizes, training data and settings,
// and the latency a call is modelled to take in sim time (controllers/configs/verifier.yaml is
// the default; a checkpoint stores the text whole).

#include <string>

#include "common/config/yaml_config.h"
#include "controllers/tts/learning/train_options.h"
#include "controllers/tts/relation/ltp_config.h"
#include "controllers/tts/relation/verifier_input.h"

namespace tts::relation {

// The paper's Table II: the VLM-only rollout took 202.6 s. Spread over that rollout's verifier
// calls (one per perceived ordered pair with a feasible relation, at every check), with the mean
// only_verifier rollout of the held-out demos here (first 10 non-annotated demos of each default
// file, 60 rollouts: 1,142.2 calls; docs/relation_predictor.md), one call models
// 202.6 s / 1,142 = 0.1774 s, so only_verifier's modelled rollout time reproduces the paper's.
inline constexpr double kPaperOnlyVlmRolloutS = 202.6;
inline constexpr double kOnlyVerifierCallsPerRollout = 1142.0;
inline constexpr double kDefaultVerifierCallS = kPaperOnlyVlmRolloutS / kOnlyVerifierCallsPerRollout;

struct VerifierNetworkConfig {
  int channels = 32;  // the first convolution's width; each of the 4 stride-2 layers doubles it (to 8x)
  int hidden = 256;   // the MLP head's width
  double dropout = 0.1;
};

struct VerifierConfig {
  std::string yaml;  // the text it was read from
  VerifierFeatureConfig features;
  VerifierNetworkConfig network;
  LtpDataConfig data;  // same keys as the LTP's: files, stride, validation_demos
  learning::TrainOptions training;
  double modelled_call_s = kDefaultVerifierCallS;  // sim time one call holds the robot
};

// Throws config::ConfigError naming the file and key.
VerifierConfig VerifierConfigFromYaml(const std::string& text, const std::string& source);
VerifierConfig LoadVerifierConfig(const std::string& path);

}  // namespace tts::relation
