#include "controllers/expert/expert_options.h"

namespace tts::controllers::expert {
namespace {

// The node of `key` for an error message (the file's own key if present, else the root).
config::ConfigNode At(const config::ConfigNode& node, const std::string& key) {
  config::ConfigNode n = node;
  size_t start = 0;
  while (true) {
    const size_t dot = key.find('.', start);
    const std::string part = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (!n.IsMap() || !n.Has(part)) return n;
    n = n[part];
    if (dot == std::string::npos) return n;
    start = dot + 1;
  }
}

void Require(bool ok, const config::ConfigNode& node, const std::string& key, const std::string& expected) {
  if (ok) return;
  const config::ConfigNode n = At(node, key);
  if (n.path() == key) n.Fail(expected);
  throw config::ConfigError(node.source() + ": key '" + key + "': expected " + expected);
}

}  // namespace

ExpertOptions ReadExpertOptions(const config::ConfigNode& node) {
  ExpertOptions o;
  config::ReadFields(node, &o);
  const auto positive = [&](double v, const char* key) { Require(v > 0, node, key, "a positive number"); };
  positive(o.control_rate_hz, "control_rate_hz");
  positive(o.descend_speed_mps, "descend_speed_mps");
  positive(o.lower_speed_mps, "lower_speed_mps");
  positive(o.grasp_force_n, "grasp_force_n");
  positive(o.transit_velocity_scale, "transit_velocity_scale");
  positive(o.transit_accel_scale, "transit_accel_scale");
  positive(o.transit_tcp_speed_mps, "transit_tcp_speed_mps");
  positive(o.linear_velocity_scale, "linear_velocity_scale");
  positive(o.lost_distance_m, "lost_distance_m");
  positive(o.open_width_m, "open_width_m");
  positive(o.max_grasp_width_m, "max_grasp_width_m");
  positive(o.rise_speed_factor, "rise_speed_factor");
  positive(o.densify_rad, "densify_rad");
  positive(o.transit_tcp_accel_mps2, "transit_tcp_accel_mps2");
  positive(o.linear_step_m, "linear_step_m");
  positive(o.linear_step_rad, "linear_step_rad");
  positive(o.max_joint_jump_rad, "max_joint_jump_rad");
  positive(o.linear_accel_scale, "linear_accel_scale");
  positive(o.linear_tcp_accel_mps2, "linear_tcp_accel_mps2");
  positive(o.segment_check_step_m, "segment_check_step_m");
  positive(o.planner.range_rad, "planner.range_rad");
  positive(o.planner.check_resolution, "planner.check_resolution");
  positive(o.planner.safety_time_limit_s, "planner.safety_time_limit_s");
  Require(o.max_consecutive_failures >= 1, node, "max_consecutive_failures", "at least 1");
  Require(o.hover_raise_tries >= 1, node, "hover_raise_tries", "at least 1");
  Require(o.planner.max_iterations >= 1, node, "planner.max_iterations", "at least 1");
  Require(o.hover_m >= 0, node, "hover_m", "a number >= 0");
  Require(o.max_grasp_width_m <= o.open_width_m, node, "max_grasp_width_m", "at most open_width_m");
  const HumanStyleOptions& h = o.human_style_options;
  Require(h.min_speed_scale > 0 && h.min_speed_scale <= h.max_speed_scale, node, "human_style_options.min_speed_scale",
          "a positive number <= max_speed_scale");
  Require(h.min_hover_m <= h.max_hover_m, node, "human_style_options.min_hover_m", "at most max_hover_m");
  Require(h.min_pause_s <= h.max_pause_s, node, "human_style_options.min_pause_s", "at most max_pause_s");
  Require(h.min_noise_hz <= h.max_noise_hz, node, "human_style_options.min_noise_hz", "at most max_noise_hz");
  Require(h.pause_probability >= 0 && h.pause_probability <= 1, node, "human_style_options.pause_probability",
          "a probability in [0, 1]");
  Require(h.noise_terms >= 0, node, "human_style_options.noise_terms", "a whole number >= 0");
  Require(o.scale_trial_probability >= 0 && o.scale_trial_probability <= 1, node, "scale_trial_probability",
          "a probability in [0, 1]");
  return o;
}

}  // namespace tts::controllers::expert
