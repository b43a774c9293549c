#include "robots/kinematics/kinematic_chain.h"

#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/robots/kinematics/kinematics_test_util.h"

namespace tts::robots {
namespace {

using kinematics_test::DhFlange;
using kinematics_test::DhTcp;
using kinematics_test::Panda;
using kinematics_test::RandomQ;
using kinematics_test::RotationDistance;
using ::testing::HasSubstr;

constexpr int kConfigurations = 1000;

TEST(KinematicChainTest, PandaArmHasSevenJointsWithUrdfLimits) {
  const KinematicChain chain(Panda(), "panda_link0", "panda_tcp");
  ASSERT_EQ(chain.num_joints(), 7);
  EXPECT_EQ(chain.joint_names().front(), "panda_joint1");
  EXPECT_EQ(chain.joint_names().back(), "panda_joint7");
  EXPECT_DOUBLE_EQ(chain.lower_limits()[3], -3.0718);
  EXPECT_DOUBLE_EQ(chain.upper_limits()[3], -0.0698);
  EXPECT_DOUBLE_EQ(chain.lower_limits()[5], -0.0175);
  EXPECT_DOUBLE_EQ(chain.upper_limits()[5], 3.7525);
  EXPECT_DOUBLE_EQ(chain.max_velocities()[0], 2.175);
  EXPECT_DOUBLE_EQ(chain.max_velocities()[6], 2.61);
}

TEST(KinematicChainTest, FlangeMatchesModifiedDhTable) {
  const KinematicChain chain(Panda(), "panda_link0", "panda_link8");
  std::mt19937_64 rng(1);
  double max_position = 0, max_rotation = 0;
  for (int k = 0; k < kConfigurations; ++k) {
    const Eigen::VectorXd q = RandomQ(chain, &rng);
    const Eigen::Isometry3d urdf = chain.FK(q);
    const Eigen::Isometry3d dh = DhFlange(q);
    max_position = std::max(max_position, (urdf.translation() - dh.translation()).norm());
    max_rotation = std::max(max_rotation, RotationDistance(urdf.linear(), dh.linear()));
  }
  EXPECT_LT(max_position, 1e-6);
  EXPECT_LT(max_rotation, 1e-6);
}

TEST(KinematicChainTest, TcpIsFlangeRotatedAndOffset) {
  const KinematicChain chain(Panda(), "panda_link0", "panda_tcp");
  std::mt19937_64 rng(2);
  double max_position = 0, max_rotation = 0;
  for (int k = 0; k < kConfigurations; ++k) {
    const Eigen::VectorXd q = RandomQ(chain, &rng);
    const Eigen::Isometry3d urdf = chain.FK(q);
    const Eigen::Isometry3d dh = DhTcp(q);
    max_position = std::max(max_position, (urdf.translation() - dh.translation()).norm());
    max_rotation = std::max(max_rotation, RotationDistance(urdf.linear(), dh.linear()));
  }
  EXPECT_LT(max_position, 1e-6);
  EXPECT_LT(max_rotation, 1e-6);
}

TEST(KinematicChainTest, ReadyPoseTcpPointsDown) {
  // At the ready pose the TCP hangs in front of the base, its z axis straight down.
  const KinematicChain chain(Panda(), "panda_link0", "panda_tcp");
  Eigen::VectorXd q(7);
  q << 0, -kinematics_test::kPi / 4, 0, -3 * kinematics_test::kPi / 4, 0, kinematics_test::kPi / 2,
      kinematics_test::kPi / 4;
  const Eigen::Isometry3d base_T_tcp = chain.FK(q);
  EXPECT_NEAR(base_T_tcp.translation().y(), 0.0, 1e-9);
  EXPECT_GT(base_T_tcp.translation().x(), 0.25);
  EXPECT_NEAR(base_T_tcp.linear().col(2).z(), -1.0, 1e-9);
}

TEST(KinematicChainTest, JointFramesAreTheLinkFrames) {
  const KinematicChain arm(Panda(), "panda_link0", "panda_tcp");
  std::mt19937_64 rng(3);
  const Eigen::VectorXd q = RandomQ(arm, &rng);
  std::vector<Eigen::Isometry3d> frames;
  arm.JointFrames(q, &frames);
  ASSERT_EQ(frames.size(), 7u);
  for (int i = 0; i < 7; ++i) {
    // The sub-chain to panda_link{i+1} uses the first i+1 joints.
    const KinematicChain sub(Panda(), "panda_link0", "panda_link" + std::to_string(i + 1));
    const Eigen::Isometry3d expected = sub.FK(q.head(i + 1));
    EXPECT_TRUE(frames[static_cast<size_t>(i)].isApprox(expected, 1e-12)) << "joint " << i + 1;
  }
}

TEST(KinematicChainTest, JacobianMatchesFiniteDifferences) {
  const KinematicChain chain(Panda(), "panda_link0", "panda_tcp");
  std::mt19937_64 rng(4);
  constexpr double kH = 1e-6;
  double max_error = 0;
  Matrix6Xd jacobian;
  for (int k = 0; k < 200; ++k) {
    const Eigen::VectorXd q = RandomQ(chain, &rng);
    chain.Jacobian(q, &jacobian);
    ASSERT_EQ(jacobian.cols(), 7);
    for (int i = 0; i < 7; ++i) {
      Eigen::VectorXd plus = q, minus = q;
      plus[i] += kH;
      minus[i] -= kH;
      const Eigen::Isometry3d tp = chain.FK(plus), tm = chain.FK(minus);
      Eigen::Matrix<double, 6, 1> column;
      column.head<3>() = (tp.translation() - tm.translation()) / (2 * kH);
      const Eigen::AngleAxisd turn(tp.linear() * tm.linear().transpose());
      column.tail<3>() = turn.angle() * turn.axis() / (2 * kH);
      max_error = std::max(max_error, (column - jacobian.col(i)).cwiseAbs().maxCoeff());
    }
  }
  EXPECT_LT(max_error, 1e-7);
}

TEST(KinematicChainTest, FkAndJacobianAgreeWithSeparateCalls) {
  const KinematicChain chain(Panda(), "panda_link0", "panda_tcp");
  std::mt19937_64 rng(5);
  const Eigen::VectorXd q = RandomQ(chain, &rng);
  Eigen::Isometry3d base_T_tip;
  Matrix6Xd both, alone;
  chain.FKAndJacobian(q, &base_T_tip, &both);
  chain.Jacobian(q, &alone);
  EXPECT_TRUE(base_T_tip.isApprox(chain.FK(q), 0.0));
  EXPECT_TRUE(both.isApprox(alone, 0.0));
}

TEST(KinematicChainTest, PrismaticFingerJacobianColumn) {
  // Through the left finger: 7 revolute joints and one prismatic joint along the hand's y.
  const KinematicChain chain(Panda(), "panda_link0", "panda_leftfinger");
  ASSERT_EQ(chain.num_joints(), 8);
  std::mt19937_64 rng(6);
  const Eigen::VectorXd q = RandomQ(chain, &rng);
  Matrix6Xd jacobian;
  chain.Jacobian(q, &jacobian);
  std::vector<Eigen::Isometry3d> frames;
  chain.JointFrames(q, &frames);
  // The hand is turned −π/4 about z from link7's frame; the finger moves along the hand's y.
  const Eigen::Vector3d finger_axis =
      frames[6].linear() *
      (Eigen::AngleAxisd(-kinematics_test::kPi / 4, Eigen::Vector3d::UnitZ()) * Eigen::Vector3d::UnitY());
  EXPECT_TRUE(jacobian.col(7).head<3>().isApprox(finger_axis, 1e-12));
  EXPECT_TRUE(jacobian.col(7).tail<3>().isZero());
  constexpr double kH = 1e-6;
  Eigen::VectorXd plus = q, minus = q;
  plus[7] += kH;
  minus[7] -= kH;
  const Eigen::Vector3d rate = (chain.FK(plus).translation() - chain.FK(minus).translation()) / (2 * kH);
  EXPECT_LT((rate - jacobian.col(7).head<3>()).norm(), 1e-7);
}

TEST(KinematicChainTest, RejectsWrongSizeQ) {
  const KinematicChain chain(Panda(), "panda_link0", "panda_tcp");
  Matrix6Xd jacobian;
  try {
    chain.FK(Eigen::VectorXd::Zero(6));
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("6 values, expected 7"));
  }
  EXPECT_THROW(chain.Jacobian(Eigen::VectorXd::Zero(8), &jacobian), std::invalid_argument);
}

TEST(KinematicChainTest, RejectsUnknownLinksNamingThem) {
  try {
    KinematicChain(Panda(), "panda_link0", "panda_tcpp");
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("tip link"));
    EXPECT_THAT(e.what(), HasSubstr("'panda_tcpp'"));
    EXPECT_THAT(e.what(), HasSubstr("panda_tcp"));  // among the links it lists
  }
  EXPECT_THROW(KinematicChain(Panda(), "world", "panda_tcp"), std::invalid_argument);
}

TEST(KinematicChainTest, RejectsBaseThatIsNotAnAncestor) {
  try {
    KinematicChain(Panda(), "panda_tcp", "panda_link0");
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("not an ancestor"));
  }
}

TEST(KinematicChainTest, RejectsMimicJointOnThePath) {
  EXPECT_THROW(KinematicChain(Panda(), "panda_link0", "panda_rightfinger"), std::invalid_argument);
}

TEST(KinematicChainTest, WithinLimits) {
  const KinematicChain chain(Panda(), "panda_link0", "panda_tcp");
  Eigen::VectorXd q = (chain.lower_limits() + chain.upper_limits()) / 2;
  EXPECT_TRUE(chain.WithinLimits(q));
  q[3] = 0.0;  // joint 4 must stay below -0.0698
  EXPECT_FALSE(chain.WithinLimits(q));
  EXPECT_TRUE(chain.WithinLimits(q, 0.1));
}

}  // namespace
}  // namespace tts::robots
