#pragma once
// The scripted expert's settings (expert_controller.h) and their one description, from which
// controllers/configs/expert.yaml is read strictly and the effective settings are dumped into
// every result record (common/config/fields.h). The defaults are the expert as it always was.
// Lengths in m, speeds in m/s, angles in rad, times in s.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/config/fields.h"
#include "controllers/expert/human_style.h"
#include "controllers/expert/ompl_planner.h"

namespace tts::controllers::expert {

struct ExpertOptions {
  double control_rate_hz = 15.0;
  double hover_m = 0.12;                 // pre-grasp height above the grasp (pick_demo)
  double descend_speed_mps = 0.15;       // approach and lift (pick_demo)
  double lower_speed_mps = 0.08;         // lowering a held object onto its support
  double grasp_force_n = 40.0;           // pick_demo
  double transit_velocity_scale = 0.35;  // of the joint velocity limits
  double transit_accel_scale = 0.3;
  double transit_tcp_speed_mps = 0.6;
  double linear_velocity_scale = 0.5;
  double lost_distance_m = 0.06;      // object centre this far from the TCP: not in the hand
  int max_consecutive_failures = 12;  // planning/grasp failures in a row before giving up

  // Gripper and grasp.
  double open_width_m = 0.08;            // the gripper fully open
  double max_grasp_width_m = 0.075;      // objects wider than this in every direction are not grasped
  double grasp_opening_margin_m = 0.02;  // opened this much wider than the object before a descent
  double reopen_below_m = 0.005;         // re-opened unless within [-below, +above] of that opening
  double reopen_above_m = 0.015;
  double grasp_hold_s = 0.3;           // the grasp primitive's hold after closing
  double release_hold_s = 0.2;         // the release primitive's hold after opening
  double missed_grasp_fraction = 0.2;  // closed below this fraction of the object's width: missed
  double min_held_width_m = 0.003;     // fingers closer than this hold nothing
  double release_margin_m = 0.03;      // release opening over the held width (when the place gives none)
  double moved_tolerance_m = 0.01;     // the grasp moved more while approaching: decide again
  double retry_delay_s = 0.5;          // after a failure, before deciding again
  // Placing: the hover above a release is max(place_hover_min_m, hover_m - place_hover_drop_m).
  double place_hover_min_m = 0.10;
  double place_hover_drop_m = 0.02;
  double retreat_m = 0.10;  // straight up after a release

  // Transit (up, over, down).
  double rise_speed_factor = 2.0;    // the rise and the final descent run at descend speed times this
  double height_tolerance_m = 0.02;  // rises and descents shorter than this are left out
  int hover_raise_tries = 4;         // hover heights tried for a collision-free IK goal
  double hover_raise_step_m = 0.04;  // raised this much each try
  double start_free_rad = 0.05;      // joint distance from the start allowed to touch (a released object)
  double densify_rad = 0.02;         // joint-space step of the planned path before timing
  double transit_tcp_accel_mps2 = 1.5;

  // Straight Cartesian segments.
  double linear_step_m = 0.005;     // IK every this far along the segment
  double linear_step_rad = 0.02;    // or every this much of its rotation
  double max_joint_jump_rad = 0.3;  // between consecutive IK solutions (a branch jump: refused)
  double linear_accel_scale = 0.3;  // of the joint acceleration limits
  double linear_tcp_accel_mps2 = 0.5;
  double segment_check_step_m = 0.01;   // collision checks along a slanted approach (human style)
  double segment_check_short_m = 0.02;  // its last stretch, where contact is meant, is not checked

  PlannerOptions planner;
  bool human_style = false;  // demonstrate like a person (expert_controller.h); for the human hand
  // Balancing: with this probability (drawn once per episode from a stream of its own, so no
  // other draw of the seed depends on it) the demonstrator does not go by the masses: it puts
  // every weight into the pan first, watches the scale tip the other way, and takes the
  // unneeded ones out again (scale_logic.cc, MakeScaleLogic's `trial`).
  double scale_trial_probability = 0.0;
  HumanStyleOptions human_style_options;
};

template <class V>
void DescribeFields(PlannerOptions& o, V& v) {
  v("limit_margin_rad", o.limit_margin_rad);
  v("check_resolution", o.check_resolution);
  v("range_rad", o.range_rad);
  v("max_iterations", o.max_iterations);
  v("safety_time_limit_s", o.safety_time_limit_s);
  v("shortcut_steps", o.shortcut_steps);
  v("smoothing_steps", o.smoothing_steps);
}

template <class V>
void DescribeFields(HumanStyleOptions& o, V& v) {
  v("min_speed_scale", o.min_speed_scale);
  v("max_speed_scale", o.max_speed_scale);
  v("min_hover_m", o.min_hover_m);
  v("max_hover_m", o.max_hover_m);
  v("max_approach_offset_m", o.max_approach_offset_m);
  v("pause_probability", o.pause_probability);
  v("min_pause_s", o.min_pause_s);
  v("max_pause_s", o.max_pause_s);
  v("max_path_noise_m", o.max_path_noise_m);
  v("noise_terms", o.noise_terms);
  v("min_noise_hz", o.min_noise_hz);
  v("max_noise_hz", o.max_noise_hz);
}

template <class V>
void DescribeFields(ExpertOptions& o, V& v) {
  v("control_rate_hz", o.control_rate_hz);
  v("hover_m", o.hover_m);
  v("descend_speed_mps", o.descend_speed_mps);
  v("lower_speed_mps", o.lower_speed_mps);
  v("grasp_force_n", o.grasp_force_n);
  v("transit_velocity_scale", o.transit_velocity_scale);
  v("transit_accel_scale", o.transit_accel_scale);
  v("transit_tcp_speed_mps", o.transit_tcp_speed_mps);
  v("linear_velocity_scale", o.linear_velocity_scale);
  v("lost_distance_m", o.lost_distance_m);
  v("max_consecutive_failures", o.max_consecutive_failures);
  v("open_width_m", o.open_width_m);
  v("max_grasp_width_m", o.max_grasp_width_m);
  v("grasp_opening_margin_m", o.grasp_opening_margin_m);
  v("reopen_below_m", o.reopen_below_m);
  v("reopen_above_m", o.reopen_above_m);
  v("grasp_hold_s", o.grasp_hold_s);
  v("release_hold_s", o.release_hold_s);
  v("missed_grasp_fraction", o.missed_grasp_fraction);
  v("min_held_width_m", o.min_held_width_m);
  v("release_margin_m", o.release_margin_m);
  v("moved_tolerance_m", o.moved_tolerance_m);
  v("retry_delay_s", o.retry_delay_s);
  v("place_hover_min_m", o.place_hover_min_m);
  v("place_hover_drop_m", o.place_hover_drop_m);
  v("retreat_m", o.retreat_m);
  v("rise_speed_factor", o.rise_speed_factor);
  v("height_tolerance_m", o.height_tolerance_m);
  v("hover_raise_tries", o.hover_raise_tries);
  v("hover_raise_step_m", o.hover_raise_step_m);
  v("start_free_rad", o.start_free_rad);
  v("densify_rad", o.densify_rad);
  v("transit_tcp_accel_mps2", o.transit_tcp_accel_mps2);
  v("linear_step_m", o.linear_step_m);
  v("linear_step_rad", o.linear_step_rad);
  v("max_joint_jump_rad", o.max_joint_jump_rad);
  v("linear_accel_scale", o.linear_accel_scale);
  v("linear_tcp_accel_mps2", o.linear_tcp_accel_mps2);
  v("segment_check_step_m", o.segment_check_step_m);
  v("segment_check_short_m", o.segment_check_short_m);
  v.Section("planner", o.planner);
  v("human_style", o.human_style);
  v("scale_trial_probability", o.scale_trial_probability);
  v.Section("human_style_options", o.human_style_options);
}

// Reads the settings over the defaults and checks them (positive rates, speeds and steps,
// ranges in order). Throws config::ConfigError naming the source and the key.
ExpertOptions ReadExpertOptions(const config::ConfigNode& node);

}  // namespace tts::controllers::expert
