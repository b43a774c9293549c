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
  fail_if(o.grasp_close_below_m < 0 || o.grasp_close_below_m > 0.08, "grasp_close_below_m",
          "an opening in [0, 0.08] m");
  fail_if(o.release_open_above_m < 0 || o.release_open_above_m > 0.08, "release_open_above_m",
          "an opening in [0, 0.08] m (0: off)");
  fail_if(o.waypoint_gate_m <= 0 || o.waypoint_gate_m > 0.2, "waypoint_gate_m", "a distance in (0, 0.2] m");
  fail_if(o.waypoint_smoothing <= 0 || o.waypoint_smoothing > 1, "waypoint_smoothing", "a weight in (0, 1]");
  fail_if(o.waypoint_lead_m < 0 || o.waypoint_lead_m > 0.2, "waypoint_lead_m", "a distance in [0, 0.2] m (0: off)");
  fail_if(o.stall_s < 0 || o.stall_s > 600, "stall_s", "seconds in [0, 600] (0: no stall recovery)");
  fail_if(o.stall_radius_m <= 0 || o.stall_radius_m > 0.2, "stall_radius_m", "a distance in (0, 0.2] m");
  fail_if(o.phase_near_m <= 0 || o.phase_near_m > 0.5, "phase_near_m", "a distance in (0, 0.5] m");
  fail_if(o.phase_empty_below_m < 0 || o.phase_empty_below_m > 0.08, "phase_empty_below_m",
          "an opening in [0, 0.08] m");
  fail_if(o.grasp_across_long_above < 0 || o.grasp_across_long_above > 1, "grasp_across_long_above",
          "a strength in [0, 1] (0: off)");
  fail_if(o.y_remember_near_m < 0 || o.y_remember_near_m > 0.5, "y_remember_near_m",
          "a distance in [0, 0.5] m (0: off)");
  fail_if(o.release_clear_m < 0 || o.release_clear_m > 0.2, "release_clear_m", "a distance in [0, 0.2] m (0: off)");
  fail_if(o.approach_within_m < 0 || o.approach_within_m > 0.2, "approach_within_m",
          "a distance in [0, 0.2] m (0: off)");
  fail_if(o.approach_clear_m < 0 || o.approach_clear_m > 0.3, "approach_clear_m", "a height in [0, 0.3] m");
  fail_if(o.look_scan_m < 0 || o.look_scan_m > 0.4, "look_scan_m", "a distance in [0, 0.4] m (0: the start pose only)");
  fail_if(o.look_again_s < 0 || o.look_again_s > 600, "look_again_s", "seconds in [0, 600] (0: never)");
  if (o.policy_checkpoint.empty()) node["policy_checkpoint"].Fail("the policy checkpoint's path");
  if (o.track_checkpoint.empty()) node["track_checkpoint"].Fail("the track predictor checkpoint's path");
  return o;
}

}  // namespace tts::controllers::tts_loop
