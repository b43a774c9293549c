#include "controllers/tts/tts_options.h"

namespace tts::controllers::tts_loop {

TtsOptions ReadTtsOptions(const config::ConfigNode& node) {
  TtsOptions o;
  config::ReadFields(node, &o);
  loop::CheckPlanningOptions(o.planning, node);
  if (o.ensemble_m < 0 || o.ensemble_m > 10) {
    if (node.IsMap() && node.Has("ensemble_m")) node["ensemble_m"].Fail("a number in [0, 10]");
  }
  const auto fail_if = [&](bool bad, const char* key, const char* expected) {
    if (bad && node.IsMap() && node.Has(key)) node[key].Fail(expected);
  };
  fail_if(o.waypoint_speed_mps <= 0 || o.waypoint_speed_mps > 1, "waypoint_speed_mps", "a speed in (0, 1] m/s");
  fail_if(o.grasp_below_top_m < 0 || o.grasp_below_top_m > 0.1, "grasp_below_top_m", "a distance in [0, 0.1] m");
  fail_if(o.waypoint_gate_m <= 0 || o.waypoint_gate_m > 0.2, "waypoint_gate_m", "a distance in (0, 0.2] m");
  fail_if(o.waypoint_smoothing <= 0 || o.waypoint_smoothing > 1, "waypoint_smoothing", "a weight in (0, 1]");
  fail_if(o.stall_s < 0 || o.stall_s > 600, "stall_s", "seconds in [0, 600] (0: no stall recovery)");
  fail_if(o.stall_radius_m <= 0 || o.stall_radius_m > 0.2, "stall_radius_m", "a distance in (0, 0.2] m");
  fail_if(o.phase_near_m <= 0 || o.phase_near_m > 0.5, "phase_near_m", "a distance in (0, 0.5] m");
  fail_if(o.phase_empty_below_m < 0 || o.phase_empty_below_m > 0.08, "phase_empty_below_m", "an opening in [0, 0.08] m");
  if (o.policy_checkpoint.empty()) node["policy_checkpoint"].Fail("the policy checkpoint's path");
  if (o.track_checkpoint.empty()) node["track_checkpoint"].Fail("the track predictor checkpoint's path");
  return o;
}

}  // namespace tts::controllers::tts_loop
