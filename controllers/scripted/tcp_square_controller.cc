#include "controllers/scripted/tcp_square_controller.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace tts::controllers {

TcpSquareOptions ReadTcpSquareOptions(const config::ConfigNode& node) {
  TcpSquareOptions o;
  if (!node.IsNull() && !node.IsMap()) node.Fail("a map of settings");
  config::FieldReader reader(node);
  DescribeFields(o, reader);
  reader.Finish();
  auto check = [&](const char* key, double value, double lo, double hi) {
    if (!(value >= lo && value <= hi))
      throw config::ConfigError(node.source() + ": " + key + ": expected a number in [" + std::to_string(lo) + ", " +
                                std::to_string(hi) + "], got " + std::to_string(value));
  };
  check("side_m", o.side_m, 0.0, 0.5);
  check("speed_mps", o.speed_mps, 0.005, 0.5);
  check("dwell_s", o.dwell_s, 0.0, 60.0);
  return o;
}

ControllerSpecs TcpSquareController::specs() const {
  ControllerSpecs s;
  s.name = "tcp_square";
  s.needs_cameras = false;
  return s;
}

void TcpSquareController::Reset(const EpisodeInfo&, const GroundTruth*) {
  started_ = false;
  last_corner_ = -1;
}

Action TcpSquareController::Step(const Observation& observation, StepReport* report) {
  if (!started_) {
    start_ = observation.robot.base_T_tcp;
    t0_s_ = observation.t_s;
    started_ = true;
  }
  // One lap: four edges, each travelled at speed_mps and followed by a dwell at its corner.
  const double s = options_.side_m;
  const Eigen::Vector3d corners[4] = {{s, 0, 0}, {s, s, 0}, {0, s, 0}, {0, 0, 0}};
  const double edge_s = s / options_.speed_mps, leg_s = edge_s + options_.dwell_s;
  const double t = observation.t_s - t0_s_;
  const long leg = static_cast<long>(std::floor(t / leg_s));
  const int corner = static_cast<int>(leg % 4);
  const Eigen::Vector3d& from = corners[(corner + 3) % 4];
  const double f = std::clamp((t - static_cast<double>(leg) * leg_s) / std::max(edge_s, 1e-9), 0.0, 1.0);
  Action a;
  a.base_T_tcp_target = start_;
  a.base_T_tcp_target.translation() += from + f * (corners[corner] - from);
  // Closes on arriving at corners 2 and 4 (indices 1, 3), opens on arriving at the others.
  const bool arrived_odd = corner % 2 == 1 && f >= 1.0;
  const bool leaving_odd = corner % 2 == 0 && f < 1.0 && leg > 0;
  a.gripper_width_m = options_.gripper && (arrived_odd || leaving_odd) ? 0.0 : 0.08;
  if (f >= 1.0 && corner != last_corner_) {
    last_corner_ = corner;
    if (report) report->events.push_back("corner " + std::to_string(corner + 1));
  }
  return a;
}

}  // namespace tts::controllers
