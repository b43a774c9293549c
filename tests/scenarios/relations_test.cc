// hold(o, c) on hand-built states, including the borderline ones of issue 3: an object on two
// others, an object over a box but not in it, a grasped object in the air, a block leaning
// against another.

#include "scenarios/relations.h"

#include <cmath>

#include <gtest/gtest.h>

#include "common/config/data_path.h"
#include "harness/demo/pick_demo.h"
#include "harness/world/scene_config.h"
#include "robots/bullet/bullet_robot.h"
#include "robots/sim/sim_robot_backend.h"
#include "scenarios/open_box.h"

namespace tts::scenarios {
namespace {

using relations::Triplet;

// An empty table with the arm held at its ready pose; objects and relation entities by hand.
struct HandBuilt {
  world::SceneConfig scene = world::LoadSceneConfig(config::ResolveDataPath("scenarios/scenes/default.yaml"));
  world::World world{scene.world};
  robots::SimRobotBackend backend{&world.robot()};
  RelationScene relations;

  HandBuilt() {
    backend.Reset(scene.initial_joints, 0.08);
    world.AddPreStepHook([this](double dt) { backend.Servo(dt); });
  }
  int Add(const world::ObjectSpec& spec, std::optional<RelationEntity> entity = std::nullopt) {
    const int o = world.AddObject(spec);
    RelationEntity e = entity.value_or(RelationEntity{});
    e.name = spec.name;
    e.object = o;
    relations.entities.push_back(e);
    return o;
  }
  int Box(const std::string& name, const Eigen::Vector3d& size, const Eigen::Vector3d& at,
          const Eigen::Matrix3d& rotation = Eigen::Matrix3d::Identity(), double mass = 0.1) {
    world::ObjectSpec s;
    s.name = name;
    s.geometry.type = robots::Geometry::Type::kBox;
    s.geometry.box_size_m = size;
    s.mass_kg = mass;
    s.pose.linear() = rotation;
    s.pose.translation() = at;
    return Add(s);
  }
  void Simulate(double seconds) {
    const double end = world.time_s() + seconds;
    while (world.time_s() < end - 1e-9) world.Step();
  }
  std::string Rel(const std::string& x, const std::string& y) const {
    return CurrentRelation(world.SceneSnapshot(), relations, x, y);
  }
  bool Hold(const std::string& x, const std::string& r, const std::string& y) const {
    return Holds(world.SceneSnapshot(), relations, Triplet{x, r, y});
  }
  void Put(int object, const Eigen::Vector3d& at, const Eigen::Matrix3d& rotation = Eigen::Matrix3d::Identity()) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = rotation;
    pose.translation() = at;
    world.SetObjectPose(object, pose);
  }
  Eigen::Isometry3d Hand() const { return world.robot().LinkPose(world.robot().description().LinkIndex("panda_hand")); }
};

TEST(Relations, ABlockOnAnotherIsOnItAndTheLowerOneIsApart) {
  HandBuilt h;
  h.Box("bottom", {0.045, 0.045, 0.045}, {0.5, 0.0, 0.0225});
  h.Box("top", {0.045, 0.045, 0.045}, {0.505, 0.005, 0.0675 + 0.0005});
  h.Box("side", {0.045, 0.045, 0.045}, {0.5, 0.15, 0.0225});
  h.Simulate(1.0);
  EXPECT_EQ(h.Rel("top", "bottom"), "on");
  EXPECT_TRUE(h.Hold("top", "on", "bottom"));
  EXPECT_FALSE(h.Hold("top", "over", "bottom"));
  EXPECT_EQ(h.Rel("bottom", "top"), "apart");
  EXPECT_EQ(h.Rel("side", "bottom"), "apart");
  EXPECT_EQ(h.Rel("top", "side"), "apart");
}

TEST(Relations, AnObjectRestingOnTwoOthersIsOnBoth) {
  HandBuilt h;
  h.Box("left", {0.04, 0.04, 0.04}, {0.5, 0.04, 0.02});
  h.Box("right", {0.04, 0.04, 0.04}, {0.5, -0.04, 0.02});
  h.Box("plank", {0.04, 0.14, 0.02}, {0.5, 0.0, 0.0505});
  h.Simulate(1.0);
  ASSERT_NEAR(h.world.ObjectPose(2).translation().z(), 0.05, 0.002) << "the plank bridges the gap";
  EXPECT_EQ(h.Rel("plank", "left"), "on");
  EXPECT_EQ(h.Rel("plank", "right"), "on");
  EXPECT_EQ(h.Rel("left", "right"), "apart");
}

TEST(Relations, OverABoxButNotInItThenInIt) {
  HandBuilt h;
  ContainerSpec box;
  box.name = "box";
  box.position_m << 0.55, -0.15;
  h.Add(MakeOpenBox(box), OpenBoxEntity(box));
  const int cube = h.Box("cube", {0.04, 0.04, 0.04}, {0.5, 0.15, 0.02});
  EXPECT_EQ(h.Rel("cube", "box"), "apart") << "on the table beside it";
  // Held above the rim (no physics step: it would fall).
  h.Put(cube, {0.55, -0.15, 0.06 + 0.03 + 0.02});
  EXPECT_EQ(h.Rel("cube", "box"), "over");
  EXPECT_TRUE(h.Hold("cube", "over", "box"));
  EXPECT_FALSE(h.Hold("cube", "in", "box"));
  // Above the rim, straddling its edge: not in, still over; resting on the rim: on.
  h.Put(cube, {0.55 + 0.09, -0.15, 0.06 + 0.035});
  EXPECT_EQ(h.Rel("cube", "box"), "over");
  h.Put(cube, {0.55 + 0.09, -0.15, 0.06 + 0.0205});
  EXPECT_EQ(h.Rel("cube", "box"), "on");
  // Lowered into it, then dropped to its floor.
  h.Put(cube, {0.55, -0.15, 0.01 + 0.02 + 0.015});
  EXPECT_EQ(h.Rel("cube", "box"), "in");
  h.Simulate(1.0);
  EXPECT_NEAR(h.world.ObjectPose(cube).translation().z(), 0.03, 0.002);
  EXPECT_EQ(h.Rel("cube", "box"), "in");
  EXPECT_EQ(h.Rel("box", "cube"), "apart");
}

TEST(Relations, ABlockLeaningAgainstAnotherIsNotOnIt) {
  HandBuilt h;
  h.Box("block", {0.045, 0.045, 0.045}, {0.5, 0.0, 0.0225});
  // A plank 0.12 m tall tilted 25 degrees toward the block, its lower edge on the table and
  // its upper part against the block's top edge.
  const double tilt = 25.0 * M_PI / 180, t = 0.02, height = 0.12;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(-tilt, Eigen::Vector3d::UnitX()).toRotationMatrix();
  // Lower front edge (toward +y) at the table; the plank leans so its top moves toward +y.
  const double edge_y = -0.0225 - height * std::sin(tilt) + 0.004;
  const Eigen::Vector3d centre(0.5, edge_y + (height / 2) * std::sin(tilt) - (t / 2) * std::cos(tilt),
                               (height / 2) * std::cos(tilt) + (t / 2) * std::sin(tilt) + 0.001);
  const int plank = h.Box("plank", {0.04, t, height}, centre, R);
  h.Simulate(1.0);
  const double lean = std::acos(std::abs(h.world.ObjectPose(plank).linear().col(2).z()));
  ASSERT_GT(lean, 10.0 * M_PI / 180) << "the plank still leans";
  ASSERT_GT(h.world.ObjectPose(plank).translation().z(), 0.03) << "it did not fall flat";
  EXPECT_EQ(h.Rel("plank", "block"), "apart");
  EXPECT_FALSE(h.Hold("plank", "on", "block"));
  EXPECT_FALSE(h.Hold("plank", "over", "block"));
  EXPECT_EQ(h.Rel("block", "plank"), "apart");
}

TEST(Relations, AGraspedObjectInTheAirByARealPick) {
  HandBuilt h;
  const int cube = h.Box("cube", {0.04, 0.04, 0.04}, {0.5, 0.05, 0.02});
  h.Box("other", {0.04, 0.04, 0.04}, {0.5, 0.05 + 0.0, 0.02 + 0.0}, Eigen::Matrix3d::Identity(), 0.1);
  // "other" sits where the cube was; move it beside it until the cube is lifted.
  h.Put(1, {0.5, -0.15, 0.02});
  EXPECT_EQ(h.Rel(kGripper, "cube"), "not_grasped");
  demo::PickOptions options;
  options.hold_s = 0.5;
  const demo::PickReport report = demo::RunPick(&h.world, &h.backend, cube, options);
  ASSERT_TRUE(report.lifted);
  EXPECT_EQ(h.Rel(kGripper, "cube"), "grasped");
  EXPECT_TRUE(h.Hold(kGripper, "grasped", "cube"));
  EXPECT_FALSE(h.Hold(kGripper, "not_grasped", "cube"));
  EXPECT_TRUE(ObjectLifted(h.world.SceneSnapshot(), h.relations, cube));
  EXPECT_EQ(h.Rel(kGripper, "other"), "not_grasped");
  // Put the other block under it: the grasped cube is over it, not on it.
  const Eigen::Vector3d at = h.world.ObjectPose(cube).translation();
  h.Put(1, {at.x(), at.y(), 0.02});
  EXPECT_EQ(h.Rel("cube", "other"), "over");
  EXPECT_LT(GripperGap(h.world.SceneSnapshot().gripper), 0.045);
}

TEST(Relations, GraspedNeedsBothPadsOnTheObject) {
  HandBuilt h;
  const int cube = h.Box("cube", {0.04, 0.04, 0.04}, {0.5, 0.2, 0.02});
  const Eigen::Isometry3d hand = h.Hand();
  const Eigen::Vector3d tcp = GripperTcp(h.world.SceneSnapshot().gripper);
  // Open hand around it, in the air: between the pads but touching neither.
  h.Put(cube, tcp, hand.linear());
  EXPECT_EQ(h.Rel(kGripper, "cube"), "not_grasped");
  EXPECT_FALSE(ObjectGrasped(h.world.SceneSnapshot(), cube));
  // Fingers closed on it.
  h.backend.Reset(h.scene.initial_joints, 0.04);
  EXPECT_NEAR(GripperGap(h.world.SceneSnapshot().gripper), 0.04, 1e-6);
  EXPECT_EQ(h.Rel(kGripper, "cube"), "grasped");
  EXPECT_TRUE(ObjectLifted(h.world.SceneSnapshot(), h.relations, cube));
  // Beside the pads (5 cm along the hand's x): not grasped.
  h.Put(cube, tcp + hand.linear() * Eigen::Vector3d(0.05, 0, 0), hand.linear());
  EXPECT_FALSE(h.Hold(kGripper, "grasped", "cube"));
}

TEST(Relations, TheGripperIsOverAnObjectBelowIt) {
  HandBuilt h;
  const int cube = h.Box("cube", {0.04, 0.04, 0.04}, {0.5, 0.2, 0.02});
  const Eigen::Vector3d tcp = GripperTcp(h.world.SceneSnapshot().gripper);
  h.Put(cube, tcp - Eigen::Vector3d(0.005, -0.01, 0.15));
  EXPECT_EQ(h.Rel(kGripper, "cube"), "over");
  EXPECT_TRUE(h.Hold(kGripper, "not_grasped", "cube")) << "over is also not grasped";
  h.Put(cube, tcp - Eigen::Vector3d(0.0, 0.0, 0.40));
  EXPECT_EQ(h.Rel(kGripper, "cube"), "not_grasped") << "too far below";
  h.Put(cube, tcp - Eigen::Vector3d(0.0, 0.1, 0.15));
  EXPECT_EQ(h.Rel(kGripper, "cube"), "not_grasped") << "to the side";
}

TEST(Relations, ARemovedObjectIsApartAndNotGrasped) {
  HandBuilt h;
  h.Box("a", {0.04, 0.04, 0.04}, {0.5, 0.0, 0.02});
  const int b = h.Box("b", {0.04, 0.04, 0.04}, {0.5, 0.0, 0.0605});
  EXPECT_EQ(h.Rel("b", "a"), "on");
  h.world.RemoveObject(b);
  EXPECT_EQ(h.Rel("b", "a"), "apart");
  EXPECT_EQ(h.Rel(kGripper, "b"), "not_grasped");
}

TEST(Relations, RelationsOutsideTheVocabularyOrPairAreRefused) {
  HandBuilt h;
  h.Box("a", {0.04, 0.04, 0.04}, {0.5, 0.0, 0.02});
  h.Box("b", {0.04, 0.04, 0.04}, {0.5, 0.2, 0.02});
  EXPECT_THROW(h.Hold("a", "beside", "b"), std::invalid_argument);
  EXPECT_THROW(h.Hold(kGripper, "on", "a"), std::invalid_argument);
  EXPECT_THROW(h.Hold("a", "grasped", "b"), std::invalid_argument);
  EXPECT_THROW(h.Hold("a", "on", kGripper), std::invalid_argument);
  EXPECT_THROW(h.Hold("a", "on", "nothing"), std::out_of_range);
}

// Relations are functions of a plain snapshot: recomputed here from poses alone (as from a
// dataset's object_poses or perceived poses), no simulator in the loop.
TEST(Relations, AreComputedFromAPlainSnapshotWithoutAWorld) {
  auto box = [](const std::string& name, const Eigen::Vector3d& at) {
    ObjectState o;
    o.name = name;
    o.geometry.type = robots::Geometry::Type::kBox;
    o.geometry.box_size_m = Eigen::Vector3d::Constant(0.04);
    o.world_T_object.translation() = at;
    return o;
  };
  SceneState state;
  state.objects = {box("a", {0.5, 0.0, 0.02}), box("b", {0.5, 0.0, 0.0605}), box("beam", {0.6, 0.3, 0.2})};
  state.objects[2].hinge_angle_rad = 0.1;
  state.gripper.world_T_hand.translation() << 0.0, 0.0, 1.0;  // far above everything
  state.gripper.world_T_left_finger = state.gripper.world_T_hand;
  state.gripper.world_T_right_finger = state.gripper.world_T_hand;
  RelationScene scene;
  for (int o = 0; o < 3; ++o) {
    RelationEntity e;
    e.name = state.objects[o].name;
    e.object = o;
    scene.entities.push_back(e);
  }
  scene.scale = ScaleBinding{};
  scene.scale->beam_object = 2;
  EXPECT_EQ(CurrentRelation(state, scene, "b", "a"), "on");
  EXPECT_EQ(CurrentRelation(state, scene, "a", "b"), "apart");
  EXPECT_EQ(CurrentRelation(state, scene, kGripper, "b"), "not_grasped");
  EXPECT_EQ(CurrentRelation(state, scene, "left_pan", "right_pan"), "higher");
  EXPECT_EQ(CurrentRelation(state, scene, "right_pan", "left_pan"), "lower");
  state.objects[1].world_T_object.translation().z() = 0.1;
  EXPECT_TRUE(Holds(state, scene, Triplet{"b", "over", "a"}));
  state.objects[1].removed = true;
  EXPECT_EQ(CurrentRelation(state, scene, "b", "a"), "apart");
  state.objects[2].hinge_angle_rad.reset();
  EXPECT_THROW(CurrentRelation(state, scene, "left_pan", "right_pan"), std::invalid_argument);
}

// The world's snapshot is the world's state: poses, removal, the hinge and the hand links.
TEST(Relations, TheWorldsSnapshotHoldsItsState) {
  HandBuilt h;
  const int a = h.Box("a", {0.04, 0.04, 0.04}, {0.5, 0.0, 0.02});
  const int b = h.Box("b", {0.04, 0.04, 0.04}, {0.5, 0.2, 0.02});
  h.world.RemoveObject(b);
  const SceneState state = h.world.SceneSnapshot();
  ASSERT_EQ(state.num_objects(), 2);
  EXPECT_EQ(state.object(a).name, "a");
  EXPECT_TRUE(state.object(a).world_T_object.isApprox(h.world.ObjectPose(a)));
  EXPECT_FALSE(state.object(a).removed);
  EXPECT_TRUE(state.object(b).removed);
  EXPECT_FALSE(state.object(a).hinge_angle_rad.has_value());
  const robots::RobotDescription& d = h.world.robot().description();
  EXPECT_TRUE(state.gripper.world_T_hand.isApprox(h.world.robot().LinkPose(d.LinkIndex("panda_hand"))));
}

}  // namespace
}  // namespace tts::scenarios
