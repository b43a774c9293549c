#pragma once
// The limits the safety layer holds every arm command to, as data (panda_safety.yaml beside
// this file). Base frame of the robot (panda_link0); metres, radians, seconds.

#include <string>

#include <Eigen/Core>

#include "robots/robot_backend.h"

namespace tts::robots {

struct SafetyLimits {
  // Joint positions: targets are kept within [lower + margin, upper - margin].
  Vector7d q_lower = Vector7d::Zero();
  Vector7d q_upper = Vector7d::Zero();
  double q_margin_rad = 0.0;
  // Joint velocity, acceleration and jerk limits (rad/s, rad/s², rad/s³): what a backend's
  // servo loop (joint_limiter.h) and the state monitor hold the arm to.
  Vector7d max_velocity = Vector7d::Zero();
  Vector7d max_acceleration = Vector7d::Zero();
  Vector7d max_jerk = Vector7d::Zero();
  // The TCP target stays inside this box, and above the table plane by the clearance.
  Eigen::Vector3d workspace_min = Eigen::Vector3d::Zero();
  Eigen::Vector3d workspace_max = Eigen::Vector3d::Zero();
  double table_z_m = 0.0;
  double table_clearance_m = 0.0;
  // The commanded TCP target moves at most this fast (its step per control period is clipped).
  double max_tcp_speed_mps = 0.0;
  // A target this far from the last accepted one (m, rad) is a corrupt command: refused.
  double max_jump_m = 0.0;
  double max_jump_rad = 0.0;
  // Control periods without a command after which the arm is stopped.
  int watchdog_missed_periods = 0;

  // Lower joint bound a target may take (q_lower + margin), and the upper one.
  Vector7d SafeLower() const { return q_lower.array() + q_margin_rad; }
  Vector7d SafeUpper() const { return q_upper.array() - q_margin_rad; }
};

// Reads a safety-limits YAML (the schema of panda_safety.yaml; every key required, unknown keys
// refused). Throws config::ConfigError naming the file, the key and what was expected.
SafetyLimits LoadSafetyLimits(const std::string& path);
// robots/safety/panda_safety.yaml from the data root.
SafetyLimits PandaSafetyLimits();

}  // namespace tts::robots
