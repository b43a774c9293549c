// The latch of waypoints against the TCP: held until reached, then the newest prediction; the
// opening always the newest.

#include "controllers/tts/policy/waypoint_latch.h"

#include <gtest/gtest.h>

namespace tts::policy {
namespace {

PolicyAction At(const Eigen::Vector3d& p, double width) {
  PolicyAction a;
  a.base_T_tcp_target.translation() = p;
  a.gripper_width_m = width;
  return a;
}

TEST(WaypointLatch, HoldsTheFirstWaypointUntilReachedThenTakesTheNext) {
  WaypointLatch latch(0.015);
  // A lift of 10 cm, predicted again at every step against the TCP as it rises.
  Eigen::Vector3d tcp(0.5, 0, 0.1);
  const PolicyAction first = latch.Follow(At(tcp + Eigen::Vector3d(0, 0, 0.1), 0.08), tcp);
  EXPECT_NEAR(first.base_T_tcp_target.translation().z(), 0.2, 1e-9);
  for (int i = 0; i < 8; ++i) {  // up to 2 cm below it
    tcp.z() += 0.01;
    const PolicyAction w = latch.Follow(At(tcp + Eigen::Vector3d(0, 0, 0.1), 0.0), tcp);
    EXPECT_NEAR(w.base_T_tcp_target.translation().z(), 0.2, 1e-9) << "step " << i;  // held
    EXPECT_EQ(w.gripper_width_m, 0.0);                                          // the newest opening
  }
  EXPECT_EQ(latch.reached(), 0);
  // Within 1.5 cm of it: the newest prediction is taken (and held from there).
  tcp.z() = 0.19;
  const PolicyAction next = latch.Follow(At(tcp + Eigen::Vector3d(0.1, 0, 0), 0.08), tcp);
  EXPECT_NEAR(next.base_T_tcp_target.translation().x(), 0.6, 1e-9);
  EXPECT_TRUE(latch.latched());
  EXPECT_EQ(latch.reached(), 1);
  latch.Reset();
  EXPECT_FALSE(latch.latched());
  EXPECT_EQ(latch.reached(), 1);  // kept: the phase mask counts waypoints since a gripper change
  const PolicyAction fresh = latch.Follow(At(Eigen::Vector3d(0.3, 0.1, 0.3), 0.08), tcp);
  EXPECT_NEAR(fresh.base_T_tcp_target.translation().x(), 0.3, 1e-9);
}

}  // namespace
}  // namespace tts::policy
