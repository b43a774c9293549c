// The simulated robot backend: joint tracking within the velocity and acceleration limits,
// TCP commands through IK, physics rates other than 240 Hz.

#include "robots/sim/sim_robot_backend.h"

#include <gtest/gtest.h>

#include "tests/support/servoed_world.h"

namespace tts::robots {
namespace {

// The default world with another physics rate.
world::WorldConfig ConfigAt(double time_step_s) {
  world::WorldConfig c = testing::DefaultWorldConfig();
  c.physics.time_step_s = time_step_s;
  return c;
}

const Vector7d kVelocityLimits = (Vector7d() << 2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61).finished();

class SimRobotBackendRates : public ::testing::TestWithParam<double> {};

TEST_P(SimRobotBackendRates, ReachesAFarJointTargetWithinTheLimits) {
  testing::ServoedWorld rig(ConfigAt(1.0 / GetParam()));
  const Vector7d start = rig.backend.ReadState().q;
  Vector7d goal = start;
  goal << 1.2, 0.3, -0.8, -1.2, 0.9, 2.4, -0.5;
  rig.backend.CommandJoints(goal);
  const double dt = rig.world.config().physics.time_step_s;
  Vector7d max_speed = Vector7d::Zero();
  Vector7d previous_dq = Vector7d::Zero();
  double max_accel = 0;
  for (int i = 0; i < static_cast<int>(4.0 / dt); ++i) {
    rig.world.Step();
    const RobotState s = rig.backend.ReadState();
    max_speed = max_speed.cwiseMax(s.dq.cwiseAbs());
    max_accel = std::max(max_accel, ((s.dq - previous_dq) / dt).cwiseAbs().maxCoeff());
    previous_dq = s.dq;
  }
  const RobotState s = rig.backend.ReadState();
  EXPECT_LT((s.q - goal).cwiseAbs().maxCoeff(), 0.01) << s.q.transpose();
  for (int j = 0; j < 7; ++j) EXPECT_LE(max_speed[j], kVelocityLimits[j] * 1.05) << "joint " << j + 1;
  EXPECT_LE(max_accel, 20.0 * 1.5) << "the largest acceleration limit is 20 rad/s²";
  EXPECT_EQ(rig.world.HealthProblem(), "");
}

INSTANTIATE_TEST_SUITE_P(PhysicsRates, SimRobotBackendRates, ::testing::Values(240.0, 500.0));

TEST(SimRobotBackend, TcpCommandIsReachedWithinAMillimetre) {
  testing::ServoedWorld rig;
  Eigen::Isometry3d target = rig.backend.ReadState().base_T_tcp;
  target.translation() += Eigen::Vector3d(0.15, -0.1, -0.2);
  target.rotate(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()));
  ASSERT_TRUE(rig.backend.CommandTcp(target));
  rig.Simulate(3.0);
  const Eigen::Isometry3d reached = rig.backend.ReadState().base_T_tcp;
  EXPECT_LT((reached.translation() - target.translation()).norm(), 0.001);
  EXPECT_LT(Eigen::AngleAxisd(reached.linear() * target.linear().transpose()).angle(), 0.01);
}

TEST(SimRobotBackend, UnreachableTcpCommandIsRefusedAndTheArmHolds) {
  testing::ServoedWorld rig;
  const Vector7d before = rig.backend.ReadState().q;
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() << 2.0, 0, 0.3;
  EXPECT_FALSE(rig.backend.CommandTcp(far));
  rig.Simulate(1.0);
  EXPECT_LT((rig.backend.ReadState().q - before).cwiseAbs().maxCoeff(), 1e-3);
}

TEST(SimRobotBackend, GripperMovesToTheCommandedWidth) {
  testing::ServoedWorld rig;
  rig.backend.GripperMove(0.03, 0.1);
  EXPECT_TRUE(rig.backend.ReadState().gripper_busy);
  rig.Simulate(1.5);
  const RobotState s = rig.backend.ReadState();
  EXPECT_FALSE(s.gripper_busy);
  EXPECT_NEAR(s.gripper_width_m, 0.03, 0.001);
  EXPECT_FALSE(s.grasp_detected);
}

}  // namespace
}  // namespace tts::robots
