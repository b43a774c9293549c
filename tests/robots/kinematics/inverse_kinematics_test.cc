#include "robots/kinematics/inverse_kinematics.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "tests/robots/kinematics/kinematics_test_util.h"

namespace tts::robots {
namespace {

using kinematics_test::Panda;
using kinematics_test::RotationDistance;
using kinematics_test::TableTopTargets;
using kinematics_test::Target;

constexpr double kPositionBound_m = 1e-3;
constexpr double kOrientationBound_rad = 0.01;

class InverseKinematicsTest : public ::testing::Test {
 protected:
  InverseKinematicsTest() : ik_(KinematicChain(Panda(), "panda_link0", "panda_tcp")) {}
  const KinematicChain& chain() const { return ik_.chain(); }

  InverseKinematics ik_;
};

// 1000 reachable table-top poses (kinematics_test_util.h defines the box) → IK from the ready
// pose with restarts → FK of the answer within 1 mm and 0.01 rad on at least 99%, and every
// answer, converged or not, within the joint limits.
TEST_F(InverseKinematicsTest, TableTopRoundTrip) {
  const std::vector<Target> targets = TableTopTargets(chain(), 1000, 7);
  int within = 0, outside_limits = 0, reported_success = 0;
  double max_position = 0, max_orientation = 0;  // over all targets, converged or not
  std::vector<int> iterations;
  for (size_t k = 0; k < targets.size(); ++k) {
    const IkResult result = ik_.Solve(targets[k].base_T_tcp, k);
    ASSERT_EQ(result.q.size(), 7);
    if (!chain().WithinLimits(result.q)) ++outside_limits;
    const Eigen::Isometry3d reached = chain().FK(result.q);
    const double position = (reached.translation() - targets[k].base_T_tcp.translation()).norm();
    const double orientation = RotationDistance(reached.linear(), targets[k].base_T_tcp.linear());
    // The reported errors are those of the returned q.
    EXPECT_NEAR(result.position_error_m, position, 1e-9);
    EXPECT_NEAR(result.orientation_error_rad, orientation, 1e-7);
    reported_success += result.success;
    if (position <= kPositionBound_m && orientation <= kOrientationBound_rad) ++within;
    max_position = std::max(max_position, position);
    max_orientation = std::max(max_orientation, orientation);
    if (result.success) {
      EXPECT_LE(position, ik_.options().position_tolerance_m);
      EXPECT_LE(orientation, ik_.options().orientation_tolerance_rad);
    }
    iterations.push_back(result.iterations);
  }
  std::sort(iterations.begin(), iterations.end());
  std::printf(
      "IK round trip: %d/%zu within 1 mm and 0.01 rad, %d converged to tolerance; max "
      "errors over all %.3g m, %.3g rad; iterations median %d, p99 %d, max %d\n",
      within, targets.size(), reported_success, max_position, max_orientation, iterations[iterations.size() / 2],
      iterations[iterations.size() * 99 / 100], iterations.back());
  EXPECT_GE(within, 990);
  EXPECT_EQ(outside_limits, 0);
}

TEST_F(InverseKinematicsTest, UnreachableTargetsFail) {
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() << 2.0, 0.0, 0.3;
  const IkResult result = ik_.Solve(far, 1);
  EXPECT_FALSE(result.success);
  EXPECT_GT(result.position_error_m, 0.9);  // the arm reaches about 0.86 m from joint 2
  EXPECT_TRUE(chain().WithinLimits(result.q));
  EXPECT_EQ(result.attempts, ik_.options().max_restarts + 1);

  far.translation() << 0.0, 0.0, -1.5;  // 1.8 m below the shoulder
  EXPECT_FALSE(ik_.Solve(far, 2).success);
}

TEST_F(InverseKinematicsTest, ReadyPoseTargetReturnsReadyPose) {
  const Eigen::VectorXd ready = PandaReadyPose();
  const IkResult result = ik_.Solve(chain().FK(ready), 3);
  ASSERT_TRUE(result.success);
  EXPECT_EQ(result.attempts, 1);
  EXPECT_LT((result.q - ready).cwiseAbs().maxCoeff(), 1e-9);
}

TEST_F(InverseKinematicsTest, NullspacePullsTowardRestPosture) {
  // A small move from the ready pose: the answer should stay near the ready pose rather than
  // wander along the self-motion manifold.
  const Eigen::VectorXd ready = PandaReadyPose();
  Eigen::Isometry3d target = chain().FK(ready);
  target.translation() += Eigen::Vector3d(0.05, -0.05, 0.05);
  const IkResult result = ik_.Solve(target, 4);
  ASSERT_TRUE(result.success);
  EXPECT_LT((result.q - ready).norm(), 0.5);
}

TEST_F(InverseKinematicsTest, SameSeedSameAnswer) {
  const std::vector<Target> targets = TableTopTargets(chain(), 20, 11);
  for (size_t k = 0; k < targets.size(); ++k) {
    // A far seed forces restarts on some of them.
    const Eigen::VectorXd seed = chain().lower_limits() * 0.9;
    const IkResult a = ik_.Solve(targets[k].base_T_tcp, seed, 99);
    const IkResult b = ik_.Solve(targets[k].base_T_tcp, seed, 99);
    EXPECT_EQ(a.q, b.q);
    EXPECT_EQ(a.iterations, b.iterations);
  }
}

TEST_F(InverseKinematicsTest, SeedOutsideLimitsIsClamped) {
  const std::vector<Target> targets = TableTopTargets(chain(), 1, 12);
  Eigen::VectorXd seed = PandaReadyPose();
  seed[3] = 1.0;  // joint 4 must be negative
  const IkResult result = ik_.Solve(targets[0].base_T_tcp, seed, 5);
  EXPECT_TRUE(chain().WithinLimits(result.q));
}

TEST_F(InverseKinematicsTest, RejectsMisfitArguments) {
  EXPECT_THROW(ik_.Solve(Eigen::Isometry3d::Identity(), Eigen::VectorXd::Zero(6), 0), std::invalid_argument);
  IkOptions options;
  options.rest_q = Eigen::VectorXd::Zero(8);
  EXPECT_THROW(InverseKinematics(chain(), options), std::invalid_argument);
  options = IkOptions();
  options.position_tolerance_m = 0;
  EXPECT_THROW(InverseKinematics(chain(), options), std::invalid_argument);
}

}  // namespace
}  // namespace tts::robots
