// World mechanics beyond grasping: compound objects, hinges, removing objects, health checks.

#include "harness/world/world.h"

#include <algorithm>
#include <utility>

#include <gtest/gtest.h>

#include "tests/support/servoed_world.h"

namespace tts::world {
namespace {

robots::Shape Box(const Eigen::Vector3d& size, const Eigen::Vector3d& at) {
  robots::Shape s;
  s.geometry.type = robots::Geometry::Type::kBox;
  s.geometry.box_size_m = size;
  s.link_T_shape.translation() = at;
  return s;
}

ObjectSpec Ball(const std::string& name, const Eigen::Vector3d& at, double mass) {
  ObjectSpec o;
  o.name = name;
  o.geometry.type = robots::Geometry::Type::kSphere;
  o.geometry.radius_m = 0.015;
  o.mass_kg = mass;
  o.pose.translation() = at;
  return o;
}

TEST(World, ARimmedTrayCarriesABallAndRendersAllItsParts) {
  testing::ServoedWorld held;
  World& w = held.world;
  ObjectSpec tray;
  tray.name = "tray";
  tray.mass_kg = 0.3;
  tray.parts = {Box({0.12, 0.12, 0.01}, {0, 0, 0.005}), Box({0.12, 0.01, 0.03}, {0, 0.055, 0.015}),
                Box({0.12, 0.01, 0.03}, {0, -0.055, 0.015}), Box({0.01, 0.12, 0.03}, {0.055, 0, 0.015}),
                Box({0.01, 0.12, 0.03}, {-0.055, 0, 0.015})};
  tray.pose.translation() << 0.5, 0.0, 0.0;
  const int t = w.AddObject(tray);
  const int b = w.AddObject(Ball("ball", {0.5, 0.0, 0.05}, 0.05));
  held.Simulate(1.0);
  EXPECT_NEAR(w.ObjectPose(t).translation().z(), 0.0, 0.002) << "the object frame, not the COM, is reported";
  EXPECT_NEAR(w.ObjectPose(b).translation().z(), 0.01 + 0.015, 0.003) << "the ball rests on the tray floor";
  int tray_shapes = 0;
  for (const VisualShape& s : w.VisualShapes()) tray_shapes += s.id == w.ObjectEntityId(t);
  EXPECT_EQ(tray_shapes, 5);
}

TEST(World, NamedPartsAreInstancesOfTheirOwnInTheSegmentation) {
  testing::ServoedWorld held;
  World& w = held.world;
  ObjectSpec beam;
  beam.name = "beam";
  beam.mass_kg = 0.0;
  beam.parts = {Box({0.3, 0.02, 0.01}, {0, 0, 0.2}), Box({0.08, 0.08, 0.01}, {0.15, 0, 0.2}),
                Box({0.08, 0.01, 0.02}, {0.15, 0.04, 0.21}), Box({0.08, 0.08, 0.01}, {-0.15, 0, 0.2})};
  beam.part_segments = {"", "left_pan", "left_pan", "right_pan"};
  beam.pose.translation() << 0.5, 0.0, 0.0;
  const int o = w.AddObject(beam);
  const int later = w.AddObject(Ball("ball", {0.3, 0.2, 0.015}, 0.05));
  const std::optional<uint16_t> left = w.ObjectPartEntityId(o, "left_pan");
  const std::optional<uint16_t> right = w.ObjectPartEntityId(o, "right_pan");
  ASSERT_TRUE(left && right);
  EXPECT_FALSE(w.ObjectPartEntityId(o, "bar"));
  EXPECT_NE(*left, *right);
  EXPECT_NE(*left, w.ObjectEntityId(o));
  EXPECT_EQ(w.EntityById(*left).kind, EntityKind::kObjectPart);
  EXPECT_EQ(w.EntityById(*left).name, "left_pan");
  EXPECT_EQ(w.EntityById(*left).index, o);
  EXPECT_EQ(w.EntityById(w.ObjectEntityId(later)).name, "ball");  // ids stay sequential
  std::vector<uint16_t> ids;
  for (const VisualShape& s : w.VisualShapes())
    if (s.id == w.ObjectEntityId(o) || s.id == *left || s.id == *right) ids.push_back(s.id);
  EXPECT_EQ(ids, (std::vector<uint16_t>{w.ObjectEntityId(o), *left, *left, *right}));

  ObjectSpec bad = beam;
  bad.name = "bad";
  bad.part_segments = {"left_pan"};  // must name every part
  EXPECT_THROW(w.AddObject(bad), std::invalid_argument);
}

TEST(World, AHingedBeamWithItsMassBelowThePivotTiltsMoreUnderMoreWeight) {
  auto tilt_with = [](double load_kg) {
    testing::ServoedWorld held;
    World& w = held.world;
    ObjectSpec beam;
    beam.name = "beam";
    beam.mass_kg = 1.0;
    beam.parts = {Box({0.04, 0.4, 0.01}, {0, 0, 0}), Box({0.08, 0.08, 0.005}, {0, 0.17, 0.0075}),
                  Box({0.08, 0.08, 0.005}, {0, -0.17, 0.0075})};
    beam.com_m = Eigen::Vector3d(0, 0, -0.08);  // ballast below the pivot: a stable balance
    beam.angular_damping = 0.5;
    beam.pose.translation() << 0.5, 0.0, 0.3;
    const int id = w.AddObject(beam);
    w.AddHinge(id, {0.5, 0.0, 0.3}, Eigen::Vector3d::UnitX());
    if (load_kg > 0) {
      ObjectSpec weight = Ball("weight", {0.5, 0.17, 0.33}, load_kg);
      weight.geometry.type = robots::Geometry::Type::kBox;  // a ball would roll off
      weight.geometry.box_size_m.setConstant(0.03);
      w.AddObject(weight);
    }
    held.Simulate(4.0);
    EXPECT_NEAR(w.ObjectPose(id).translation().z(), 0.3, 0.002) << "held at its pivot";
    return w.HingeAngle(id);
  };
  const double none = tilt_with(0.0), light = tilt_with(0.05), heavy = tilt_with(0.2);
  EXPECT_NEAR(none, 0.0, 0.005);
  // The load sits at +y: the beam turns that side down, i.e. negatively about +x.
  EXPECT_LT(light, -0.01);
  EXPECT_LT(heavy, light - 0.05);
}

TEST(World, ARemovedObjectNoLongerCollidesOrRenders) {
  testing::ServoedWorld held;
  World& w = held.world;
  const int low = w.AddObject(Ball("low", {0.5, 0.0, 0.015}, 0.1));
  const int high = w.AddObject(Ball("high", {0.5, 0.0, 0.05}, 0.1));
  held.Simulate(0.5);
  EXPECT_GT(w.ObjectPose(high).translation().z(), 0.04) << "resting on the other ball";
  w.RemoveObject(low);
  held.Simulate(0.5);
  EXPECT_NEAR(w.ObjectPose(high).translation().z(), 0.015, 0.002) << "fell to the table";
  EXPECT_TRUE(w.ObjectRemoved(low));
  for (const VisualShape& s : w.VisualShapes()) EXPECT_NE(s.id, w.ObjectEntityId(low));
  EXPECT_EQ(w.HealthProblem(), "");
}

TEST(World, AnObjectThroughTheTableIsAHealthProblem) {
  testing::ServoedWorld held;
  World& w = held.world;
  const int b = w.AddObject(Ball("b", {0.5, 0.0, 0.3}, 0.1));
  Eigen::Isometry3d below = Eigen::Isometry3d::Identity();
  below.translation() << 0.5, 0.0, -0.2;
  w.SetObjectPose(b, below);
  EXPECT_NE(w.HealthProblem().find("through the table"), std::string::npos);
}

TEST(World, ContactsNameTheRobotLinkAndTheObjectTouchingIt) {
  testing::ServoedWorld held;
  World& w = held.world;
  const auto& links = w.robot().description().links;
  int hand = -1;
  for (int l = 0; l < static_cast<int>(links.size()); ++l)
    if (links[l].name == "panda_hand") hand = l;
  ASSERT_GE(hand, 0);
  // A block in the hand's body (its box lies 0.7-5.7 cm along the hand frame's z), and a ball
  // on the table far from the arm.
  const Eigen::Isometry3d hand_pose = w.robot().LinkPose(hand);
  ObjectSpec block;
  block.name = "block";
  block.geometry.type = robots::Geometry::Type::kBox;
  block.geometry.box_size_m = Eigen::Vector3d::Constant(0.02);
  block.mass_kg = 0.05;
  block.pose.translation() = hand_pose * Eigen::Vector3d(0, 0, 0.032);
  const int in_hand = w.AddObject(block);
  const int ball = w.AddObject(Ball("ball", {0.5, 0.4, 0.015}, 0.1));
  EXPECT_TRUE(w.RobotObjectContacts().empty()) << "before any step";
  w.Step();
  const std::vector<std::pair<int, int>> contacts = w.RobotObjectContacts();
  EXPECT_NE(std::find(contacts.begin(), contacts.end(), std::make_pair(hand, in_hand)), contacts.end());
  for (const auto& c : contacts) EXPECT_NE(c.second, ball) << links[c.first].name << " touches the ball";
  // Taken out of the world, it touches nothing.
  w.RemoveObject(in_hand);
  w.Step();
  for (const auto& c : w.RobotObjectContacts()) EXPECT_NE(c.second, in_hand);
}

}  // namespace
}  // namespace tts::world
