#include "controllers/expert/ompl_planner.h"

#include <gtest/gtest.h>

#include "controllers/expert/arm_model.h"
#include "controllers/expert/trajectory.h"
#include "tests/controllers/expert/fake_ground_truth.h"

namespace tts::controllers::expert {
namespace {

class OmplPlannerTest : public ::testing::Test {
 protected:
  ArmModel arm;
  FakeGroundTruth truth{&arm};

  Vector7d Ik(const Eigen::Vector3d& p) {
    const auto q = arm.Solve(TopDownPose(p, 0.0), Vector7d(robots::PandaReadyPose()));
    EXPECT_TRUE(q.has_value());
    return *q;
  }
  StateValidity Valid() {
    return [this](const Vector7d& q) { return truth.ArmCollisionFree(q, {}); };
  }
};

TEST_F(OmplPlannerTest, FreeSpaceGivesTheDirectSegment) {
  const Vector7d a = Ik({0.5, 0.25, 0.2}), b = Ik({0.5, -0.25, 0.2});
  const JointPath path = PlanJointPath(a, b, arm.lower(), arm.upper(), Valid(), 1);
  ASSERT_TRUE(path.ok());
  EXPECT_EQ(path.waypoints.size(), 2u);
}

TEST_F(OmplPlannerTest, GoesAroundABoxObstacle) {
  const Vector7d a = Ik({0.5, 0.25, 0.15}), b = Ik({0.5, -0.25, 0.15});
  // A wall between the two poses, from the table up to 0.35 m.
  truth.obstacles.push_back({{0.35, -0.04, -0.05}, {0.7, 0.04, 0.35}});
  ASSERT_FALSE(SegmentValid(a, b, Valid())) << "the obstacle must block the direct path";
  const JointPath path = PlanJointPath(a, b, arm.lower(), arm.upper(), Valid(), 7);
  ASSERT_TRUE(path.ok()) << ToString(path.status);
  EXPECT_GT(path.waypoints.size(), 2u);
  EXPECT_TRUE(path.waypoints.front().isApprox(a));
  EXPECT_TRUE(path.waypoints.back().isApprox(b));
  for (std::size_t i = 0; i + 1 < path.waypoints.size(); ++i)
    EXPECT_TRUE(SegmentValid(path.waypoints[i], path.waypoints[i + 1], Valid(), 0.01)) << "edge " << i;
  for (const Vector7d& q : path.waypoints) {
    EXPECT_TRUE(((q - arm.lower()).array() >= 0).all());
    EXPECT_TRUE(((arm.upper() - q).array() >= 0).all());
  }
}

TEST_F(OmplPlannerTest, SameSeedSamePath) {
  const Vector7d a = Ik({0.5, 0.25, 0.15}), b = Ik({0.5, -0.25, 0.15});
  truth.obstacles.push_back({{0.35, -0.04, -0.05}, {0.7, 0.04, 0.35}});
  const JointPath p1 = PlanJointPath(a, b, arm.lower(), arm.upper(), Valid(), 42);
  const JointPath p2 = PlanJointPath(a, b, arm.lower(), arm.upper(), Valid(), 42);
  ASSERT_TRUE(p1.ok() && p2.ok());
  ASSERT_EQ(p1.waypoints.size(), p2.waypoints.size());
  for (std::size_t i = 0; i < p1.waypoints.size(); ++i) EXPECT_TRUE(p1.waypoints[i].isApprox(p2.waypoints[i]));
}

TEST_F(OmplPlannerTest, ReportsInvalidEndpoints) {
  const Vector7d a = Ik({0.5, 0.25, 0.15}), b = Ik({0.5, -0.25, 0.15});
  truth.obstacles.push_back({{0.4, 0.2, 0.0}, {0.6, 0.3, 0.3}});
  EXPECT_EQ(PlanJointPath(a, b, arm.lower(), arm.upper(), Valid(), 1).status, PlanStatus::kInvalidStart);
  EXPECT_EQ(PlanJointPath(b, a, arm.lower(), arm.upper(), Valid(), 1).status, PlanStatus::kInvalidGoal);
}

}  // namespace
}  // namespace tts::controllers::expert
