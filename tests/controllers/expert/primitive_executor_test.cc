#include "controllers/expert/primitive_executor.h"

#include <gtest/gtest.h>

#include "controllers/expert/arm_model.h"
#include "controllers/expert/ompl_planner.h"
#include "controllers/expert/trajectory.h"
#include "tests/controllers/expert/fake_ground_truth.h"

namespace tts::controllers::expert {
namespace {

constexpr double kDt = 1.0 / 15;

// Joint samples of a planned transit around an obstacle, timed within the given limits.
std::vector<Vector7d> PlannedSamples(const ArmModel& arm, const TimingLimits& limits) {
  FakeGroundTruth truth(&arm);
  truth.obstacles.push_back({{0.35, -0.04, -0.05}, {0.7, 0.04, 0.35}});
  const Vector7d ready(robots::PandaReadyPose());
  const Vector7d a = *arm.Solve(TopDownPose({0.5, 0.25, 0.15}, 0.0), ready);
  const Vector7d b = *arm.Solve(TopDownPose({0.5, -0.25, 0.15}, 0.0), ready);
  const JointPath path = PlanJointPath(
      a, b, arm.lower(), arm.upper(), [&](const Vector7d& q) { return truth.ArmCollisionFree(q, {}); }, 3);
  EXPECT_TRUE(path.ok());
  std::vector<Vector7d> samples = TimeParameterize(Densify(path.waypoints, 0.02), limits, kDt);
  samples.insert(samples.begin(), a);
  return samples;
}

TEST(TrajectoryTest, PlannedTransitStaysWithinVelocityAndAccelerationLimits) {
  const ArmModel arm;
  TimingLimits limits;
  limits.max_velocity = arm.max_velocity() * 0.35;
  limits.max_acceleration = ArmModel::MaxAcceleration() * 0.3;
  const std::vector<Vector7d> s = PlannedSamples(arm, limits);
  ASSERT_GT(s.size(), 10u);
  Vector7d previous_velocity = Vector7d::Zero();
  for (std::size_t k = 1; k < s.size(); ++k) {
    const Vector7d v = (s[k] - s[k - 1]) / kDt;
    for (int j = 0; j < 7; ++j) {
      EXPECT_LE(std::abs(v[j]), limits.max_velocity[j] * 1.001) << "step " << k << " joint " << j;
      // Between control steps the velocity changes by at most a (generous) acceleration bound:
      // sampling spreads the profile's acceleration over two periods at most.
      EXPECT_LE(std::abs(v[j] - previous_velocity[j]) / kDt, 2.0 * limits.max_acceleration[j] + 1e-6)
          << "step " << k << " joint " << j;
    }
    previous_velocity = v;
  }
  // Ends at rest: the last step is short.
  EXPECT_LT(((s[s.size() - 1] - s[s.size() - 2]) / kDt).cwiseAbs().maxCoeff(), 0.2);
}

TEST(TrajectoryTest, TcpSpeedLimitHolds) {
  const ArmModel arm;
  const Vector7d ready(robots::PandaReadyPose());
  std::vector<Vector7d> path;
  std::vector<Eigen::Vector3d> tcp;
  for (int k = 0; k <= 40; ++k) {  // a 20 cm straight descent
    const Eigen::Vector3d p(0.5, 0.0, 0.3 - 0.005 * k);
    path.push_back(*arm.Solve(TopDownPose(p, 0.0), path.empty() ? ready : path.back()));
    tcp.push_back(p);
  }
  TimingLimits limits;
  limits.max_velocity = arm.max_velocity() * 0.5;
  limits.max_acceleration = ArmModel::MaxAcceleration() * 0.3;
  limits.max_tcp_speed_mps = 0.15;
  limits.max_tcp_accel_mps2 = 0.5;
  const std::vector<Vector7d> s = TimeParameterize(path, limits, kDt, &tcp);
  ASSERT_FALSE(s.empty());
  EXPECT_TRUE(s.back().isApprox(path.back()));
  Eigen::Vector3d previous = tcp.front();
  for (const Vector7d& q : s) {
    const Eigen::Vector3d p = arm.FK(q).translation();
    EXPECT_LE((p - previous).norm() / kDt, 0.15 * 1.02);
    previous = p;
  }
  // 20 cm at 15 cm/s with 0.5 m/s² ramps: about 1.6 s.
  EXPECT_NEAR(s.size() * kDt, 0.2 / 0.15 + 0.15 / 0.5, 0.2);
}

TEST(PrimitiveExecutorTest, StreamsOneTargetPerStepThenSettles) {
  PrimitiveExecutor executor;
  executor.Reset(Eigen::Isometry3d::Identity(), 0.08);
  std::vector<Eigen::Isometry3d> targets(5, Eigen::Isometry3d::Identity());
  for (int k = 0; k < 5; ++k) targets[k].translation().x() = 0.01 * (k + 1);
  executor.Push(Primitive::Move("move", targets));
  executor.Push(Primitive::Gripper("grasp", 0.0, 40.0));
  robots::RobotState state;
  for (int k = 0; k < 5; ++k) {
    const Action a = executor.Step(state);
    EXPECT_DOUBLE_EQ(a.base_T_tcp_target.translation().x(), 0.01 * (k + 1));
    EXPECT_DOUBLE_EQ(a.gripper_width_m, 0.08);
  }
  // Not arrived: holds the last target (until the settle timeout).
  state.base_T_tcp = Eigen::Isometry3d::Identity();
  EXPECT_EQ(executor.Step(state).base_T_tcp_target.translation().x(), 0.05);
  EXPECT_EQ(executor.current(), "move");
  // Arrived and at rest: the grasp starts within the same step and persists.
  state.base_T_tcp = targets.back();
  const Action grasp = executor.Step(state);
  EXPECT_EQ(executor.current(), "grasp");
  EXPECT_DOUBLE_EQ(grasp.gripper_width_m, 0.0);
  EXPECT_DOUBLE_EQ(grasp.grasp_force_n, 40.0);
  state.gripper_busy = false;
  for (int k = 0; k < 10; ++k) executor.Step(state);
  EXPECT_TRUE(executor.idle());
  EXPECT_DOUBLE_EQ(executor.Step(state).gripper_width_m, 0.0);  // still holding
}

}  // namespace
}  // namespace tts::controllers::expert
