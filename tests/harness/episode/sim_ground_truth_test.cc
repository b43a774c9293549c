// SimGroundTruth: object truths from the world (compound boxes, removed objects) and the arm
// collision check against the table and the objects, with `ignore` and held objects; for the
// Panda, and for the human hand (the ghost Panda is checked, the hand's own bodies are not).

#include "harness/episode/sim_ground_truth.h"

#include <gtest/gtest.h>

#include "common/config/data_path.h"
#include "harness/rig/sim_rig.h"
#include "harness/world/scene_config.h"
#include "robots/kinematics/inverse_kinematics.h"

namespace tts::episode {
namespace {

using robots::Vector7d;

class SimGroundTruthTest : public ::testing::TestWithParam<rig::Embodiment> {
 protected:
  SimGroundTruthTest() {
    world::SceneConfig scene = world::LoadSceneConfig(config::ResolveDataPath("scenarios/scenes/default.yaml"));
    scene.objects.clear();
    rig = std::make_unique<rig::SimRig>(scene, 64, 64, GetParam());
    truth = std::make_unique<SimGroundTruth>(&rig->world(), nullptr);
    ready = Vector7d(robots::PandaReadyPose());
  }
  // A static box (12 cm: it reaches the fingers and the hand from the TCP) at a point.
  int BoxAt(const std::string& name, const Eigen::Vector3d& position, double size = 0.12) {
    world::ObjectSpec o;
    o.name = name;
    o.geometry.type = robots::Geometry::Type::kBox;
    o.geometry.box_size_m = Eigen::Vector3d::Constant(size);
    o.mass_kg = 0.0;
    o.pose.translation() = position;
    return rig->world().AddObject(o);
  }
  Eigen::Vector3d TcpAt(const Vector7d& q) {
    return rig->world().config().world_T_robot_base * rig->backend().ik().chain().FK(q).translation();
  }
  Vector7d Solve(const Eigen::Vector3d& world_p) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
    pose.translation() = rig->world().config().world_T_robot_base.inverse() * world_p;
    const robots::IkResult r = rig->backend().ik().Solve(pose, 0);
    EXPECT_TRUE(r.success);
    return Vector7d(r.q);
  }

  std::unique_ptr<rig::SimRig> rig;
  std::unique_ptr<SimGroundTruth> truth;
  Vector7d ready;
};

TEST_P(SimGroundTruthTest, ReadyPoseIsFreeAndAHandInTheTableIsNot) {
  EXPECT_TRUE(truth->ArmCollisionFree(ready, {}));
  EXPECT_FALSE(truth->ArmCollisionFree(Solve({0.5, 0.0, -0.02}), {}));
  EXPECT_TRUE(truth->ArmCollisionFree(Solve({0.5, 0.0, 0.10}), {}));
}

TEST_P(SimGroundTruthTest, ObjectsCollideUnlessIgnoredOrRemoved) {
  const int box = BoxAt("obstacle", TcpAt(ready));
  EXPECT_FALSE(truth->ArmCollisionFree(ready, {}));
  EXPECT_TRUE(truth->ArmCollisionFree(ready, {"obstacle"}));
  EXPECT_FALSE(truth->ArmCollisionFree(ready, {"no_such_object"}));
  rig->world().RemoveObject(box);
  EXPECT_TRUE(truth->ArmCollisionFree(ready, {}));
  const controllers::ObjectTruth o = truth->Object("obstacle");
  EXPECT_FALSE(o.present);
  // Moved objects are seen where they are now.
  const int other = BoxAt("mover", {0.8, 0.5, 0.025});
  EXPECT_TRUE(truth->ArmCollisionFree(ready, {}));
  rig->world().SetObjectPose(other, Eigen::Isometry3d(Eigen::Translation3d(TcpAt(ready))));
  EXPECT_FALSE(truth->ArmCollisionFree(ready, {}));
}

TEST_P(SimGroundTruthTest, CompoundObjectsReportTheirPartsBoundingBoxCentredOnThePose) {
  world::ObjectSpec bin;
  bin.name = "bin";
  bin.mass_kg = 0.0;
  robots::Shape floor, wall;
  floor.geometry.box_size_m << 0.2, 0.2, 0.01;
  floor.link_T_shape.translation() << 0, 0, 0.005;
  wall.geometry.box_size_m << 0.01, 0.2, 0.06;
  wall.link_T_shape.translation() << 0.095, 0, 0.03;
  bin.parts = {floor, wall};
  bin.pose.translation() << 0.6, 0.2, 0.0;
  rig->world().AddObject(bin);
  const controllers::ObjectTruth o = truth->Object("bin");
  EXPECT_EQ(o.geometry.type, robots::Geometry::Type::kBox);
  EXPECT_TRUE(o.geometry.box_size_m.isApprox(Eigen::Vector3d(0.2, 0.2, 0.06)));
  EXPECT_TRUE(o.world_T_object.translation().isApprox(Eigen::Vector3d(0.6, 0.2, 0.03)));
  EXPECT_THROW(truth->Object("nothing"), std::out_of_range);
  EXPECT_TRUE(truth->Goal().empty());  // no task
}

TEST_P(SimGroundTruthTest, AHeldObjectMovesWithTheHand) {
  // A cube between the closed pads, held (mass > 0), then a wall where the cube (not the
  // hand) would pass.
  const Vector7d q = Solve({0.5, 0.0, 0.2});
  rig->backend().Reset(q, 0.05);
  rig->world().Step();
  world::ObjectSpec cube;
  cube.name = "cube";
  cube.geometry.box_size_m = Eigen::Vector3d::Constant(0.05);
  cube.mass_kg = 0.1;
  cube.pose.translation() = TcpAt(q);
  rig->world().AddObject(cube);
  EXPECT_TRUE(truth->ArmCollisionFree(q, {})) << "the held cube is not an obstacle to the hand";
  // A slab just below the cube: only the cube reaches it.
  const int slab = BoxAt("slab", TcpAt(q) - Eigen::Vector3d(0, 0, 0.04), 0.04);
  EXPECT_FALSE(truth->ArmCollisionFree(q, {})) << "penetrating";
  rig->world().SetObjectPose(slab, Eigen::Isometry3d(Eigen::Translation3d(TcpAt(q) - Eigen::Vector3d(0, 0, 0.05))));
  EXPECT_FALSE(truth->ArmCollisionFree(q, {}));
  EXPECT_TRUE(truth->ArmCollisionFree(q, {"slab"}));
}

INSTANTIATE_TEST_SUITE_P(Embodiments, SimGroundTruthTest,
                         ::testing::Values(rig::Embodiment::kRobot, rig::Embodiment::kHuman),
                         [](const ::testing::TestParamInfo<rig::Embodiment>& p) { return rig::ToString(p.param); });

}  // namespace
}  // namespace tts::episode
