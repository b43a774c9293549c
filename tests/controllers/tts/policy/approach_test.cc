// The approach from above: up, across at the clear height, down only over the waypoint.

#include "controllers/tts/policy/approach.h"

#include <gtest/gtest.h>

namespace tts::policy {
namespace {

const ApproachOptions kOptions{0.02, 0.06};  // x's top at z = 0.04: across at 0.10

TEST(Approach, OverTheWaypointTheTcpGoesToIt) {
  const ApproachTarget t = ApproachFromAbove({0.41, 0.1, 0.15}, {0.40, 0.1, 0.02}, 0.04, kOptions);
  EXPECT_TRUE(t.descending);
  EXPECT_TRUE(t.position.isApprox(Eigen::Vector3d(0.40, 0.1, 0.02)));
}

TEST(Approach, LowAndAwayItRisesStraightUpFirst) {
  // dpp_seen seed 5002: the hand at the melon's height, the melon rolled 3 cm on.
  const ApproachTarget t = ApproachFromAbove({0.37, -0.07, 0.03}, {0.34, -0.07, 0.02}, 0.04, kOptions);
  EXPECT_FALSE(t.descending);
  EXPECT_TRUE(t.position.isApprox(Eigen::Vector3d(0.37, -0.07, 0.10)));
}

TEST(Approach, AtTheClearHeightItMovesAcrossNoLower) {
  const ApproachTarget t = ApproachFromAbove({0.30, 0.0, 0.095}, {0.40, 0.1, 0.02}, 0.04, kOptions);
  EXPECT_FALSE(t.descending);
  EXPECT_TRUE(t.position.isApprox(Eigen::Vector3d(0.40, 0.1, 0.10)));
  // A waypoint above the clear height keeps its own height.
  const ApproachTarget high = ApproachFromAbove({0.30, 0.0, 0.2}, {0.40, 0.1, 0.18}, 0.04, kOptions);
  EXPECT_TRUE(high.position.isApprox(Eigen::Vector3d(0.40, 0.1, 0.18)));
}

}  // namespace
}  // namespace tts::policy
