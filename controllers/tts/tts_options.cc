#include "controllers/tts/tts_options.h"

namespace tts::controllers::tts_loop {

TtsOptions ReadTtsOptions(const config::ConfigNode& node) {
  TtsOptions o;
  config::ReadFields(node, &o);
  loop::CheckPlanningOptions(o.planning, node);
  if (o.ensemble_m < 0 || o.ensemble_m > 10) {
    if (node.IsMap() && node.Has("ensemble_m")) node["ensemble_m"].Fail("a number in [0, 10]");
  }
  if (o.policy_checkpoint.empty()) node["policy_checkpoint"].Fail("the policy checkpoint's path");
  if (o.track_checkpoint.empty()) node["track_checkpoint"].Fail("the track predictor checkpoint's path");
  return o;
}

}  // namespace tts::controllers::tts_loop
