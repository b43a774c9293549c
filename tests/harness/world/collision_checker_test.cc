// Collision queries against the world's scene: the table and present objects are obstacles,
// removed ones are not, the clearance counts, a skipped object is no obstacle, and a moved
// object is checked where the query puts it and left where it was.

#include "harness/world/collision_checker.h"

#include <gtest/gtest.h>

#include "harness/world/world.h"
#include "robots/bullet/bullet_robot.h"
#include "tests/support/servoed_world.h"

namespace tts::world {
namespace {

ObjectSpec Cube(const std::string& name, const Eigen::Vector3d& at) {
  ObjectSpec o;
  o.name = name;
  o.geometry.type = robots::Geometry::Type::kBox;
  o.geometry.box_size_m = Eigen::Vector3d::Constant(0.04);
  o.mass_kg = 0.0;  // static: stays where it is put
  o.pose.translation() = at;
  return o;
}

Eigen::Isometry3d At(double x, double y, double z) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() << x, y, z;
  return t;
}

TEST(CollisionChecker, ObjectsAndTheTableAreObstaclesWithinTheClearance) {
  testing::ServoedWorld held;
  World& w = held.world;
  const int a = w.AddObject(Cube("a", {0.5, 0.0, 0.02}));
  const int b = w.AddObject(Cube("b", {0.5, 0.3, 0.02}));
  const robots::RobotDescription& arm = w.robot().description();
  CollisionChecker checker(&w, arm);
  checker.Sync();
  // The hand's collision box: 6 x 20 x 5 cm, its centre 3.2 cm up the hand frame's z.
  const int hand = arm.LinkIndex("panda_hand");
  ASSERT_TRUE(checker.HasGeometry(hand));

  EXPECT_TRUE(checker.LinkTouchesScene(hand, At(0.5, 0.0, 0.01), 0.005, {})) << "in cube a";
  EXPECT_FALSE(checker.LinkTouchesScene(hand, At(0.5, 0.0, 0.01), 0.005, {a})) << "a skipped";
  EXPECT_FALSE(checker.LinkTouchesScene(hand, At(0.3, -0.3, 0.5), 0.005, {})) << "in the air";
  EXPECT_TRUE(checker.LinkTouchesScene(hand, At(0.3, -0.3, -0.03), 0.005, {})) << "in the table";

  // b moved for the query onto a: a hit; b itself stays where it was.
  EXPECT_TRUE(checker.ObjectTouchesScene(b, At(0.5, 0.0, 0.03), 0.005, {b}));
  EXPECT_FALSE(checker.ObjectTouchesScene(b, At(0.5, 0.0, 0.2), 0.005, {b})) << "above a, clear";
  EXPECT_TRUE(checker.ObjectTouchesScene(b, At(0.5, 0.0, 0.07), 0.02, {b})) << "1 cm above a, within 2 cm";
  EXPECT_FALSE(checker.ObjectTouchesScene(b, At(0.5, 0.0, 0.07), 0.005, {b})) << "1 cm above a, beyond 5 mm";
  EXPECT_TRUE(checker.LinkTouchesScene(hand, At(0.5, 0.3, 0.01), 0.005, {})) << "b is back in place";

  // Removed: no longer an obstacle, once synced.
  w.RemoveObject(a);
  checker.Sync();
  EXPECT_FALSE(checker.LinkTouchesScene(hand, At(0.5, 0.0, 0.01), 0.005, {}));
}

TEST(CollisionChecker, ArmLinksAgainstEachOther) {
  testing::ServoedWorld held;
  const robots::RobotDescription& arm = held.world.robot().description();
  CollisionChecker checker(&held.world, arm);
  const int hand = arm.LinkIndex("panda_hand"), base = arm.LinkIndex("panda_link0");
  EXPECT_TRUE(checker.LinksTouch(hand, At(0.0, 0.0, 0.05), base, At(0, 0, 0), 0.005));
  EXPECT_FALSE(checker.LinksTouch(hand, At(0.5, 0.0, 0.5), base, At(0, 0, 0), 0.005));
}

}  // namespace
}  // namespace tts::world
