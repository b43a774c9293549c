#include "controllers/tts/policy/phase_mask.h"

#include <gtest/gtest.h>

#include "controllers/tts/policy/waypoint_follower.h"

namespace tts::policy {
namespace {

// x at (0.4, 0.1), y at (0.6, -0.15), both perceived.
Anchors Scene() {
  Anchors a;
  a.position[kAnchorTcp] = {0.4, 0.1, 0.2};
  a.position[kAnchorX] = {0.4, 0.1, 0.04};
  a.position[kAnchorY] = {0.6, -0.15, 0.05};
  a.seen[kAnchorX] = a.seen[kAnchorY] = true;
  return a;
}

std::vector<bool> Allowed(bool closed, double opening, Eigen::Vector2d tcp, std::optional<Eigen::Vector2d> change) {
  return PhaseAnchors(Scene(), HandPhase{closed, opening, tcp, change}, PhaseMaskOptions{});
}

TEST(PhaseMask, AnOpenHandAwayFromYMayGoOnlyToX) {
  // Over x before the grasp (dsb_seen seed 1001 drifted away here against the TCP).
  EXPECT_EQ(Allowed(false, 0.08, {0.4, 0.1}, std::nullopt), (std::vector<bool>{false, true, false}));
  // A release long ago elsewhere does not open the TCP.
  EXPECT_EQ(Allowed(false, 0.08, {0.4, 0.1}, Eigen::Vector2d(0.6, -0.15)), (std::vector<bool>{false, true, false}));
}

TEST(PhaseMask, JustReleasedOverYTheRetreatIsAllowed) {
  EXPECT_EQ(Allowed(false, 0.08, {0.61, -0.14}, Eigen::Vector2d(0.6, -0.15)), (std::vector<bool>{true, true, true}));
}

TEST(PhaseMask, HoldingXGoesToYOrLiftsNearTheGrasp) {
  EXPECT_EQ(Allowed(true, 0.04, {0.4, 0.1}, Eigen::Vector2d(0.4, 0.1)), (std::vector<bool>{true, false, true}));
  // one_tcp_waypoint: one lift, then on to y.
  const HandPhase lifted{true, 0.04, {0.4, 0.1}, Eigen::Vector2d(0.4, 0.1), 1};
  EXPECT_EQ(PhaseAnchors(Scene(), lifted, {}), (std::vector<bool>{true, false, true}));
  PhaseMaskOptions once;
  once.one_tcp_waypoint = true;
  EXPECT_EQ(PhaseAnchors(Scene(), lifted, once), (std::vector<bool>{false, false, true}));
  // one_lift: the same while holding; just released, the retreat stays allowed.
  PhaseMaskOptions lift;
  lift.one_lift = true;
  EXPECT_EQ(PhaseAnchors(Scene(), lifted, lift), (std::vector<bool>{false, false, true}));
  const HandPhase not_lifted{true, 0.04, {0.4, 0.1}, Eigen::Vector2d(0.4, 0.1), 0};
  EXPECT_EQ(PhaseAnchors(Scene(), not_lifted, lift), (std::vector<bool>{true, false, true}));
  const HandPhase retreated{false, 0.08, {0.61, -0.14}, Eigen::Vector2d(0.6, -0.15), 1};
  EXPECT_EQ(PhaseAnchors(Scene(), retreated, lift), (std::vector<bool>{true, true, true}));
  EXPECT_EQ(PhaseAnchors(Scene(), retreated, once), (std::vector<bool>{false, true, true}));
  // Lifted and carried away from the grasp: only y.
  EXPECT_EQ(Allowed(true, 0.04, {0.5, 0.0}, Eigen::Vector2d(0.4, 0.1)), (std::vector<bool>{false, false, true}));
}

TEST(PhaseMask, ClosedOnNothingIsNotCarrying) {
  EXPECT_TRUE(HoldingNothing(HandPhase{true, 0.001, {0, 0}, std::nullopt}, PhaseMaskOptions{}));
  EXPECT_FALSE(HoldingNothing(HandPhase{true, 0.04, {0, 0}, std::nullopt}, PhaseMaskOptions{}));
  EXPECT_FALSE(HoldingNothing(HandPhase{false, 0.001, {0, 0}, std::nullopt}, PhaseMaskOptions{}));
  EXPECT_EQ(Allowed(true, 0.001, {0.4, 0.1}, Eigen::Vector2d(0.4, 0.1)), (std::vector<bool>{true, true, false}));
}

TEST(PhaseMask, YNotPerceivedIsNeverNear) {
  Anchors a = Scene();
  a.seen[kAnchorY] = false;
  const auto allowed = PhaseAnchors(a, HandPhase{false, 0.08, {0.6, -0.15}, std::nullopt}, PhaseMaskOptions{});
  EXPECT_EQ(allowed, (std::vector<bool>{false, true, false}));
}

PolicyAction Opening(double w) {
  PolicyAction a;
  a.gripper_width_m = w;
  return a;
}

TEST(KeepGrip, ClosesOnlyAgainstX) {
  for (int anchor : {kAnchorTcp, kAnchorX, kAnchorY}) {
    PolicyAction a = Opening(0.0);
    KeepGripUnlessAtAnchor(anchor, /*closed=*/false, 0.04, 0.08, &a);
    EXPECT_DOUBLE_EQ(a.gripper_width_m, anchor == kAnchorX ? 0.0 : 0.08) << anchor;
  }
}

TEST(KeepGrip, OpensAgainstXOrYButNotTheTcp) {
  for (int anchor : {kAnchorTcp, kAnchorX, kAnchorY}) {
    PolicyAction a = Opening(0.08);
    KeepGripUnlessAtAnchor(anchor, /*closed=*/true, 0.04, 0.08, &a);
    EXPECT_DOUBLE_EQ(a.gripper_width_m, anchor == kAnchorTcp ? 0.0 : 0.08) << anchor;
  }
}

TEST(KeepGrip, NoChangeAskedIsLeftAlone) {
  PolicyAction a = Opening(0.03);
  KeepGripUnlessAtAnchor(kAnchorTcp, /*closed=*/true, 0.04, 0.08, &a);
  EXPECT_DOUBLE_EQ(a.gripper_width_m, 0.03);
}

// dpp_perturbed: the cube taken out of the closed hand, lifted at (0.45, 0, 0.11); the policy's
// next waypoint is the cube, on the table at the view's edge.
TEST(OpenEmptyHand, ClosedOnNothingTheFollowerOpensWhereTheTcpIs) {
  const Eigen::Vector3d tcp(0.45, 0.0, 0.11), cube(0.31, -0.19, 0.02);
  robots::RobotState robot;
  robot.base_T_tcp = Eigen::Isometry3d::Identity();
  robot.base_T_tcp.translation() = tcp;
  robot.gripper_width_m = 0.0;
  PolicyAction next = Opening(0.08);
  next.base_T_tcp_target.translation() = cube;

  WaypointFollower unchanged;
  unchanged.Reset(robot);
  const controllers::Action led = unchanged.Step(next, robot);  // the closed hand led towards the cube
  EXPECT_TRUE(unchanged.closed());
  EXPECT_DOUBLE_EQ(led.gripper_width_m, 0.0);
  EXPECT_LT(led.base_T_tcp_target.translation().z(), tcp.z());

  ASSERT_TRUE(OpenEmptyHandHere(HandPhase{true, 0.0, tcp.head<2>(), std::nullopt}, PhaseMaskOptions{}, tcp, 0.08, &next));
  EXPECT_TRUE(next.base_T_tcp_target.translation().isApprox(tcp));
  WaypointFollower follower;
  follower.Reset(robot);
  const controllers::Action opened = follower.Step(next, robot);
  EXPECT_FALSE(follower.closed());
  EXPECT_TRUE(follower.waiting_for_gripper());
  EXPECT_TRUE(opened.base_T_tcp_target.translation().isApprox(tcp));
}

TEST(OpenEmptyHand, HoldingSomethingOrOpenIsLeftAlone) {
  const Eigen::Vector3d tcp(0.45, 0.0, 0.11), x(0.31, -0.19, 0.02);
  for (const HandPhase& hand : {HandPhase{true, 0.04, tcp.head<2>(), std::nullopt},
                                HandPhase{false, 0.0, tcp.head<2>(), std::nullopt}}) {
    PolicyAction next = Opening(0.0);
    next.base_T_tcp_target.translation() = x;
    EXPECT_FALSE(OpenEmptyHandHere(hand, PhaseMaskOptions{}, tcp, 0.08, &next));
    EXPECT_TRUE(next.base_T_tcp_target.translation().isApprox(x));
    EXPECT_DOUBLE_EQ(next.gripper_width_m, 0.0);
  }
}

}  // namespace
}  // namespace tts::policy
