// Where over y to let x go: away from what lies in y along y's long centre line, near the
// centre among equals; nothing in y, or no room, leaves the policy's waypoint as it is.

#include <cmath>

#include <gtest/gtest.h>

#include "controllers/tts/policy/release_spot.h"

namespace tts::policy {
namespace {

// The right pan as perceived: 16 cm across the beam (x), 8 cm along it.
TopRectangle Pan() { return {{0.58, -0.16}, 0.0, 0.08, 0.04}; }

TEST(ReleaseSpot, NothingInYLeavesTheWaypoint) {
  EXPECT_FALSE(ReleaseSpot(Pan(), 0.02, {}, {}).has_value());
}

TEST(ReleaseSpot, OneWeightInTheMiddleSendsXToAnEnd) {
  const auto spot = ReleaseSpot(Pan(), 0.02, {{0.58, -0.16}}, {});
  ASSERT_TRUE(spot.has_value());
  // The ends are 8 - 2 - 0.8 cm from the centre; the first of the two equals is taken.
  EXPECT_NEAR(spot->x(), 0.58 - 0.052, 1e-9);
  EXPECT_NEAR(spot->y(), -0.16, 1e-9);
}

TEST(ReleaseSpot, TwoWeightsSideBySideAlongTheBeamLeaveTheOtherEnd) {
  // Both at the middle's near side: the spot is at an end, on the centre line.
  const auto spot = ReleaseSpot(Pan(), 0.02, {{0.575, -0.14}, {0.585, -0.18}}, {});
  ASSERT_TRUE(spot.has_value());
  EXPECT_NEAR(std::abs(spot->x() - 0.58), 0.052, 1e-9);
  // One weight at an end already: the other end.
  const auto other = ReleaseSpot(Pan(), 0.02, {{0.58 - 0.05, -0.16}, {0.58, -0.16}}, {});
  ASSERT_TRUE(other.has_value());
  EXPECT_NEAR(other->x(), 0.58 + 0.052, 1e-9);
}

TEST(ReleaseSpot, TheLongSideMayBeTurned) {
  TopRectangle box = Pan();
  box.long_yaw_rad = M_PI / 2;  // long along y
  const auto spot = ReleaseSpot(box, 0.02, {{0.58, -0.16}}, {});
  ASSERT_TRUE(spot.has_value());
  EXPECT_NEAR(spot->x(), 0.58, 1e-9);
  EXPECT_NEAR(std::abs(spot->y() + 0.16), 0.052, 1e-9);
}

TEST(ReleaseSpot, ASquareTopHasNoLongSideToSpreadAlong) {
  const TopRectangle box{{0.61, -0.17}, 0.0, 0.085, 0.08};  // a 16 x 16 cm box, seen a little short
  EXPECT_FALSE(ReleaseSpot(box, 0.02, {{0.61, -0.17}}, {}).has_value());
}

TEST(ReleaseSpot, NoRoomAlongTheLongSideLeavesTheWaypoint) {
  // A bar 8 cm long as y, x 7 cm long along it: nothing fits beside anything.
  const TopRectangle bar{{0.5, 0.0}, 0.0, 0.04, 0.02};
  EXPECT_FALSE(ReleaseSpot(bar, 0.035, {{0.5, 0.0}}, {}).has_value());
}

TEST(ReleaseSpot, OnlyObjectsOnYsTopAreOccupants) {
  const std::vector<Eigen::Vector2d> objects = {{0.58, -0.16}, {0.66, -0.16}, {0.58, -0.215}, {0.36, 0.0}, {0.58, 0.16}};
  const auto in = Occupants(Pan(), objects, {});
  ASSERT_EQ(in.size(), 2u);  // the middle, and 8 cm out at the end (within the 1 cm allowance)
  EXPECT_EQ(in[0], objects[0]);
  EXPECT_EQ(in[1], objects[1]);
}

}  // namespace
}  // namespace tts::policy
