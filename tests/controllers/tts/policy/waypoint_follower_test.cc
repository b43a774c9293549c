// The waypoint follower: bounded steps towards the waypoint, the gripper changes only near it
// and the arm holds until the fingers have stopped.

#include "controllers/tts/policy/waypoint_follower.h"

#include <gtest/gtest.h>

namespace tts::policy {
namespace {

robots::RobotState At(const Eigen::Vector3d& p, double width) {
  robots::RobotState r;
  r.base_T_tcp = Eigen::Isometry3d::Identity();
  r.base_T_tcp.translation() = p;
  r.gripper_width_m = width;
  return r;
}

PolicyAction Waypoint(const Eigen::Vector3d& p, double width) {
  PolicyAction w;
  w.base_T_tcp_target.translation() = p;
  w.gripper_width_m = width;
  return w;
}

WaypointFollowerOptions Options() {
  WaypointFollowerOptions o;
  o.control_period_s = 0.1;
  o.max_speed_mps = 0.1;  // 1 cm a step
  o.max_turn_rps = 1.0;   // 0.1 rad a step
  o.gripper_gate_m = 0.015;
  return o;
}

TEST(WaypointFollower, StepsTowardsTheWaypointAtTheSpeedLimit) {
  WaypointFollower f(Options());
  const auto robot = At({0.5, 0, 0.3}, 0.08);
  f.Reset(robot);
  PolicyAction w = Waypoint({0.5, 0.1, 0.3}, 0.08);
  w.base_T_tcp_target.linear() = Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const auto a = f.Step(w, robot);
  EXPECT_NEAR(a.base_T_tcp_target.translation().y(), 0.01, 1e-9);
  EXPECT_NEAR(Eigen::AngleAxisd(a.base_T_tcp_target.rotation()).angle(), 0.1, 1e-6);
  EXPECT_DOUBLE_EQ(a.gripper_width_m, 0.08);
  // Within a step: the waypoint itself.
  const auto near = f.Step(Waypoint({0.5, 0.004, 0.3}, 0.08), robot);
  EXPECT_NEAR(near.base_T_tcp_target.translation().y(), 0.004, 1e-9);
}

TEST(WaypointFollower, TheGripperClosesOnlyNearTheWaypointAndTheArmWaitsForIt) {
  WaypointFollower f(Options());
  auto robot = At({0.5, 0, 0.1}, 0.08);
  f.Reset(robot);
  // Asked to close 5 cm away: it keeps moving, open.
  auto a = f.Step(Waypoint({0.5, 0, 0.05}, 0.0), robot);
  EXPECT_DOUBLE_EQ(a.gripper_width_m, 0.08);
  EXPECT_NEAR(a.base_T_tcp_target.translation().z(), 0.09, 1e-9);
  // 1 cm away: it closes and holds where it is.
  robot = At({0.5, 0, 0.06}, 0.08);
  a = f.Step(Waypoint({0.5, 0, 0.05}, 0.0), robot);
  EXPECT_DOUBLE_EQ(a.gripper_width_m, 0.0);
  EXPECT_TRUE(f.waiting_for_gripper());
  // While the fingers move, a waypoint far away does not move the arm.
  for (double width : {0.07, 0.05, 0.04}) {
    robot.gripper_width_m = width;
    a = f.Step(Waypoint({0.5, 0, 0.3}, 0.0), robot);
    EXPECT_NEAR(a.base_T_tcp_target.translation().z(), 0.06, 1e-9);
    EXPECT_TRUE(f.waiting_for_gripper());
  }
  // The fingers stopped (on the object): after two still steps the arm moves on, closed.
  for (int i = 0; i < 3 && f.waiting_for_gripper(); ++i) a = f.Step(Waypoint({0.5, 0, 0.3}, 0.0), robot);
  EXPECT_FALSE(f.waiting_for_gripper());
  a = f.Step(Waypoint({0.5, 0, 0.3}, 0.0), robot);
  EXPECT_NEAR(a.base_T_tcp_target.translation().z(), 0.07, 1e-9);
  EXPECT_DOUBLE_EQ(a.gripper_width_m, 0.0);
  EXPECT_TRUE(f.closed());
}

TEST(WaypointFollower, AGripperThatNeverSettlesIsWaitedForAtMostTheLimit) {
  auto o = Options();
  o.gripper_wait_max_s = 0.5;
  WaypointFollower f(o);
  auto robot = At({0.5, 0, 0.1}, 0.0);
  f.Reset(robot);
  EXPECT_TRUE(f.closed());
  f.Step(Waypoint({0.5, 0, 0.1}, 0.08), robot);  // open
  int steps = 0;
  for (; f.waiting_for_gripper() && steps < 20; ++steps) {
    robot.gripper_width_m += 0.002;  // 2 cm/s, never still
    f.Step(Waypoint({0.5, 0, 0.1}, 0.08), robot);
  }
  EXPECT_GE(steps, 5);  // 0.5 s of 0.1 s steps (5, or 6 with rounding)
  EXPECT_LE(steps, 6);
}

TEST(WaypointFollower, WithALeadThePathIsSteppedFromTheLastCommandNotTheLaggingTcp) {
  WaypointFollowerOptions o = Options();
  o.lead_m = 0.03;
  WaypointFollower f(o);
  auto robot = At({0.5, 0, 0.3}, 0.08);
  f.Reset(robot);
  const PolicyAction down = Waypoint({0.5, 0, 0.1}, 0.08);
  auto a = f.Step(down, robot);
  EXPECT_NEAR(a.base_T_tcp_target.translation().z(), 0.29, 1e-9);
  // The arm lags 1 cm behind and drifts 5 mm sideways: the next command continues the straight
  // path from the last one (without a lead it would start from the drifted TCP).
  robot = At({0.505, 0, 0.30}, 0.08);
  a = f.Step(down, robot);
  EXPECT_NEAR(a.base_T_tcp_target.translation().x(), 0.5, 1e-9);
  EXPECT_NEAR(a.base_T_tcp_target.translation().z(), 0.28, 1e-9);
  // Blocked (the TCP does not follow): the command stays within lead_m of it.
  for (int i = 0; i < 10; ++i) a = f.Step(down, robot);
  EXPECT_LE((a.base_T_tcp_target.translation() - robot.base_T_tcp.translation()).norm(), 0.03 + 0.01 + 1e-9);
  o.lead_m = 0;
  WaypointFollower g(o);
  g.Reset(At({0.5, 0, 0.3}, 0.08));
  g.Step(down, At({0.5, 0, 0.3}, 0.08));
  EXPECT_NEAR(g.Step(down, robot).base_T_tcp_target.translation().x(), 0.505, 1e-3);
}

}  // namespace
}  // namespace tts::policy
