#pragma once
// Time parameterisation of joint paths: a piecewise-linear path (densified) is followed with
// a path-speed profile that respects per-joint velocity and acceleration limits and, when
// TCP positions are given, a TCP speed limit; forward/backward passes over the points make
// it start and end at rest. The result is sampled at the control period: each sample is the
// configuration to command at one control step.

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "robots/robot_backend.h"

namespace tts::controllers::expert {

using robots::Vector7d;

struct TimingLimits {
  Vector7d max_velocity = Vector7d::Constant(1.0);      // rad/s
  Vector7d max_acceleration = Vector7d::Constant(2.0);  // rad/s²
  double max_tcp_speed_mps = 0.0;                       // 0: no TCP speed limit
  double max_tcp_accel_mps2 = 0.0;                      // 0: none
};

// Inserts points so that no joint moves more than `max_step_rad` between neighbours.
std::vector<Vector7d> Densify(const std::vector<Vector7d>& path, double max_step_rad);

// Samples q(k·dt), k = 1..K, of the path traversed from rest to rest within the limits; the
// last sample is the path's end. `tcp` (same size as path, optional) gives the TCP position
// at each point, for the TCP speed limit. An empty or single-point path gives no samples.
std::vector<Vector7d> TimeParameterize(const std::vector<Vector7d>& path, const TimingLimits& limits, double dt_s,
                                       const std::vector<Eigen::Vector3d>* tcp = nullptr);

}  // namespace tts::controllers::expert
