#pragma once
// A scripted TCP motion as a controller would stream it: poses on the straight line (and the
// shortest rotation) from one TCP pose to another at a constant speed, one per control period.
// For `tts robot move` and the hardware tests.

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Geometry>

namespace tts::robots {

// Poses from `from` (excluded) to `to` (included), spaced by speed/rate_hz along the line (m)
// and by rotation_speed/rate_hz in angle (rad), whichever needs more steps.
inline std::vector<Eigen::Isometry3d> StraightTcpPath(const Eigen::Isometry3d& from, const Eigen::Isometry3d& to,
                                                      double speed_mps, double rotation_speed_radps, double rate_hz) {
  const double distance = (to.translation() - from.translation()).norm();
  const Eigen::Quaterniond qa(from.linear()), qb(to.linear());
  const double angle = qa.angularDistance(qb);
  const int steps = std::max(
      1, static_cast<int>(std::ceil(std::max(distance / speed_mps * rate_hz, angle / rotation_speed_radps * rate_hz))));
  std::vector<Eigen::Isometry3d> path;
  for (int k = 1; k <= steps; ++k) {
    const double s = static_cast<double>(k) / steps;
    Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
    p.linear() = qa.slerp(s, qb).toRotationMatrix();
    p.translation() = from.translation() + s * (to.translation() - from.translation());
    path.push_back(p);
  }
  return path;
}

}  // namespace tts::robots
