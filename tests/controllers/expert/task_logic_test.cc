// The expert's stacking and pick-and-place logic (and the goal dispatch) on hand-set ground
// truth, no simulator.

#include "controllers/expert/task_logic.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "tests/controllers/expert/fake_ground_truth.h"

namespace tts::controllers::expert {
namespace {

ObjectTruth Box(const std::string& name, const Eigen::Vector3d& size, const Eigen::Vector3d& centre,
                double mass_kg = 0.1, double yaw_rad = 0.0) {
  ObjectTruth o;
  o.name = name;
  o.geometry.type = robots::Geometry::Type::kBox;
  o.geometry.box_size_m = size;
  o.mass_kg = mass_kg;
  o.world_T_object.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  o.world_T_object.translation() = centre;
  return o;
}

TEST(TaskLogic, TheGoalsShapePicksTheLogicAndOddGoalsAreRefused) {
  EXPECT_NE(MakeTaskLogic({{"a", "on", "b"}, {"gripper", "not_grasped", "a"}}), nullptr);
  EXPECT_NE(MakeTaskLogic({{"a", "in", "box"}}), nullptr);
  EXPECT_NE(MakeTaskLogic({{"left_pan", "level", "right_pan"}}), nullptr);
  EXPECT_THROW(MakeTaskLogic({{"gripper", "not_grasped", "a"}}), std::invalid_argument) << "no goal left";
  EXPECT_THROW(MakeTaskLogic({{"a", "on", "b"}, {"c", "in", "box"}}), std::invalid_argument) << "mixed";
  EXPECT_THROW(MakeTaskLogic({{"a", "over", "b"}}), std::invalid_argument);
}

TEST(TaskLogic, StackingGoesBottomUpWhateverTheGoalsOrder) {
  FakeGroundTruth truth;
  const std::unique_ptr<TaskLogic> logic = MakeTaskLogic({{"c", "on", "b"}, {"b", "on", "a"}});
  std::optional<MoveDecision> next = logic->Next(truth, 0.0);
  ASSERT_TRUE(next);
  EXPECT_EQ(next->object, "b");
  EXPECT_EQ(next->destination, "a");
  truth.relations = {{"b", "on", "a"}};
  next = logic->Next(truth, 1.0);
  ASSERT_TRUE(next);
  EXPECT_EQ(next->object, "c");
  EXPECT_EQ(next->destination, "b");
  truth.relations = {{"b", "on", "a"}, {"c", "on", "b"}};
  EXPECT_FALSE(logic->Next(truth, 2.0)) << "the goal holds: nothing to do";
}

TEST(TaskLogic, StackingPlacesOnTheSupportsTopCentreAlongItsHeading) {
  FakeGroundTruth truth;
  truth.objects = {Box("a", {0.06, 0.04, 0.04}, {0.5, 0.1, 0.02}, 0.1, 0.3),
                   Box("b", {0.04, 0.04, 0.04}, {0.4, 0, 0.02})};
  const std::unique_ptr<TaskLogic> logic = MakeTaskLogic({{"b", "on", "a"}});
  const std::optional<PlaceTarget> p = logic->Place(truth, {"b", "a", ""});
  ASSERT_TRUE(p);
  EXPECT_EQ(p->destination, "a");
  EXPECT_EQ(p->over, (Triplet{"b", "over", "a"}));
  EXPECT_EQ(p->placed, (Triplet{"b", "on", "a"}));
  EXPECT_NEAR(p->point_world.x(), 0.5, 1e-12);
  EXPECT_NEAR(p->point_world.y(), 0.1, 1e-12);
  EXPECT_NEAR(p->point_world.z(), 0.04, 1e-12) << "the top of a";
  ASSERT_TRUE(p->heading_rad);
  EXPECT_NEAR(std::remainder(*p->heading_rad - 0.3, M_PI / 2), 0.0, 1e-9);
  EXPECT_NEAR(p->symmetry_rad, M_PI / 2, 1e-12);
}

TEST(TaskLogic, PickAndPlaceGoesInGoalOrderAndAvoidsWhatIsInTheBox) {
  FakeGroundTruth truth;
  const ObjectTruth box = Box("box", {0.20, 0.14, 0.06}, {0.5, 0.0, 0.03}, 0.0);
  truth.objects = {box, Box("x", {0.04, 0.04, 0.04}, {0.3, 0.2, 0.02}), Box("y", {0.04, 0.04, 0.04}, {0.5, 0.0, 0.03})};
  const std::unique_ptr<TaskLogic> logic = MakeTaskLogic({{"x", "in", "box"}, {"y", "in", "box"}});
  std::optional<MoveDecision> next = logic->Next(truth, 0.0);
  ASSERT_TRUE(next);
  EXPECT_EQ(next->object, "x");
  truth.relations = {{"x", "in", "box"}};
  next = logic->Next(truth, 0.0);
  ASSERT_TRUE(next);
  EXPECT_EQ(next->object, "y");

  // y sits in the box's middle: x goes to a free spot away from it, on the floor.
  const std::optional<PlaceTarget> p = logic->Place(truth, {"x", "box", ""});
  ASSERT_TRUE(p);
  EXPECT_EQ(p->placed, (Triplet{"x", "in", "box"}));
  EXPECT_GT((p->point_world.head<2>() - Eigen::Vector2d(0.5, 0.0)).norm(), 0.04);
  EXPECT_LT(std::abs(p->point_world.x() - 0.5), 0.10);
  EXPECT_LT(std::abs(p->point_world.y()), 0.07);
  EXPECT_NEAR(p->point_world.z(), 0.012, 1e-12) << "floor top: the box's bottom + 12 mm";
  EXPECT_FALSE(logic->Place(truth, {"x", "nothing", ""})) << "no such box";
}

TEST(TaskLogic, AFreeSpotInAnEmptyContainerIsItsCentreAndMovesAwayFromOccupants) {
  const ObjectTruth box = Box("box", {0.20, 0.14, 0.06}, {0.5, 0.1, 0.03}, 0.0, 0.4);
  const Eigen::Vector2d centre(0.5, 0.1);
  EXPECT_NEAR((FreeSpotInContainer(box, 0.02, {}) - centre).norm(), 0.0, 1e-12);
  const Eigen::Vector2d spot = FreeSpotInContainer(box, 0.02, {centre});
  EXPECT_GT((spot - centre).norm(), 0.03);
  // Still inside the interior (wall 12 mm, radius 20 mm), in the box frame.
  const Eigen::Vector3d local = box.world_T_object.inverse() * Eigen::Vector3d(spot.x(), spot.y(), 0.03);
  EXPECT_LE(std::abs(local.x()), 0.10 - 0.012 - 0.02 + 1e-9);
  EXPECT_LE(std::abs(local.y()), 0.07 - 0.012 - 0.02 + 1e-9);
}

}  // namespace
}  // namespace tts::controllers::expert
