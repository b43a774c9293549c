#pragma once
// Settings of the `tts` controller (controllers/configs/tts.yaml documents every key): the
// planning side (loop/planning_options.h, its keys at the top level), the Track Predictor and
// Action Policy checkpoints, and how the policy's action chunks become one action per step.

#include <string>

#include "common/config/fields.h"
#include "controllers/tts/loop/planning_options.h"

namespace tts::controllers::tts_loop {

struct TtsOptions {
  loop::PlanningOptions planning;
  std::string policy_checkpoint = "controllers/checkpoints/policy.pt";
  std::string track_checkpoint = "controllers/checkpoints/track.pt";
  // Temporal ensembling of the overlapping chunks (ACT): the action of a step is the weighted
  // mean of every chunk's prediction for it, weight exp(-ensemble_m * i) with i = 0 the oldest.
  // Off: the newest chunk's first action.
  bool ensemble = true;
  double ensemble_m = 0.1;
};

// Reads and checks the settings. Throws config::ConfigError naming the source and the key.
TtsOptions ReadTtsOptions(const config::ConfigNode& node);

template <class V>
void DescribeFields(TtsOptions& o, V& v) {
  loop::DescribePlanningFields(o.planning, v);
  v("policy_checkpoint", o.policy_checkpoint);
  v("track_checkpoint", o.track_checkpoint);
  v("ensemble", o.ensemble);
  v("ensemble_m", o.ensemble_m);
}

}  // namespace tts::controllers::tts_loop
