#include "controllers/tts/policy/approach.h"

#include <algorithm>

namespace tts::policy {

ApproachTarget ApproachFromAbove(const Eigen::Vector3d& tcp, const Eigen::Vector3d& waypoint, double anchor_top_z,
                                 const ApproachOptions& options) {
  if ((tcp.head<2>() - waypoint.head<2>()).norm() <= options.within_m) return {waypoint, true};
  const double clear_z = std::max(waypoint.z(), anchor_top_z + options.clear_m);
  // A centimetre's slack, so that the rise does not stop just short of the height and hover.
  if (tcp.z() < clear_z - 0.01) return {Eigen::Vector3d(tcp.x(), tcp.y(), clear_z), false};
  return {Eigen::Vector3d(waypoint.x(), waypoint.y(), clear_z), false};
}

}  // namespace tts::policy
