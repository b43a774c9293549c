#pragma once
// Where the TCP heads for a waypoint against x or y (issue 13; tts.yaml approach_within_m,
// approach_clear_m): down onto the anchor from above, never across it at its height. Run
// without it, a waypoint against x that moved as x moved led the hand, low over the table,
// after the object it was pushing: in dpp_seen seed 5002 the bitter melon (a capsule) rolled
// ahead of the fingers from x = 0.35 m to the robot's base (x = 0.01 m), out of both views and
// out of reach. The expert's demos come down over x from its hover height; this puts that
// order back when the policy's waypoint does not keep it:
//  - the TCP more than within_m (xy) from the waypoint and lower than the anchor's perceived
//    top + clear_m: straight up first;
//  - at or above that height: across, no lower than it;
//  - within within_m: to the waypoint itself (the descent; a grasp or a release may follow).
// Reads the TCP, the waypoint and the anchor's perceived top only.

#include <Eigen/Core>

namespace tts::policy {

struct ApproachOptions {
  double within_m = 0.02;  // xy distance from the waypoint below which the TCP may descend to it
  double clear_m = 0.06;   // the height above the anchor's top the TCP moves across at
};

struct ApproachTarget {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  bool descending = false;  // the waypoint itself: a gripper change may happen there
};

ApproachTarget ApproachFromAbove(const Eigen::Vector3d& tcp, const Eigen::Vector3d& waypoint, double anchor_top_z,
                                 const ApproachOptions& options);

}  // namespace tts::policy
