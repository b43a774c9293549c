// The simulated cameras against geometry computed by hand: depth where a known box's top face
// projects, the segmentation id at every visible object's centre, the wrist camera riding on
// the hand.

#include "harness/sensors/sim_cameras.h"

#include <gtest/gtest.h>

#include "common/config/data_path.h"
#include "common/vision/camera_model.h"
#include "harness/rig/sim_rig.h"
#include "robots/bullet/bullet_robot.h"

namespace tts::sensors {
namespace {

world::SceneConfig DefaultScene() {
  return world::LoadSceneConfig(config::ResolveDataPath("scenarios/scenes/default.yaml"));
}

world::ObjectSpec Box(const std::string& name, const Eigen::Vector3d& size, const Eigen::Vector3d& centre, double yaw) {
  world::ObjectSpec o;
  o.name = name;
  o.geometry.type = robots::Geometry::Type::kBox;
  o.geometry.box_size_m = size;
  o.pose.translation() = centre;
  o.pose.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return o;
}

uint16_t IdAt(const robots::CameraFrame& f, const Eigen::Vector2d& uv) {
  const auto px = vision::PixelOf(f.K, uv);
  return px ? f.segmentation.at(px->x(), px->y()) : robots::kBackgroundId;
}

TEST(SimCameras, DepthAtTheTopFaceOfAKnownBoxIsTheTrueDistance) {
  for (const auto& [w, h] : std::vector<std::pair<int, int>>{{1280, 720}, {128, 128}}) {
    world::SceneConfig scene = DefaultScene();
    scene.objects = {Box("box", {0.10, 0.08, 0.06}, {0.55, 0.1, 0.03}, 0.3)};
    rig::SimRig rig(scene, w, h);
    const std::vector<robots::CameraFrame> frames = rig.cameras().Capture();
    const robots::CameraFrame& f = frames[0];
    ASSERT_EQ(f.name, "third_person");
    // A few points on the top face, not only its centre.
    for (const Eigen::Vector3d& p :
         {Eigen::Vector3d(0.55, 0.1, 0.06), Eigen::Vector3d(0.57, 0.11, 0.06), Eigen::Vector3d(0.53, 0.09, 0.06)}) {
      const Eigen::Vector2d uv = vision::Project(f.K, f.world_T_cam, p);
      const auto px = vision::PixelOf(f.K, uv);
      ASSERT_TRUE(px.has_value());
      // The pixel's centre ray hits the top face at a slightly different point: compare with
      // the true depth along that ray.
      const Eigen::Vector2d centre = px->cast<double>() + Eigen::Vector2d(0.5, 0.5);
      const Eigen::Vector3d ray_far = vision::Unproject(f.K, f.world_T_cam, centre, 1.0);
      const Eigen::Vector3d eye = f.world_T_cam.translation();
      const double s = (0.06 - eye.z()) / (ray_far.z() - eye.z());
      const double true_depth = vision::Depth(f.world_T_cam, eye + s * (ray_far - eye));
      EXPECT_NEAR(f.depth_m.at(px->x(), px->y()), true_depth, 0.002) << w << "x" << h << " at " << p.transpose();
      EXPECT_EQ(f.segmentation.at(px->x(), px->y()), rig.world().ObjectEntityId(0));
    }
  }
}

TEST(SimCameras, SegmentationAtEveryVisibleObjectCentreIsThatObject) {
  rig::SimRig rig(DefaultScene(), 640, 360);
  const std::vector<robots::CameraFrame> frames = rig.cameras().Capture();
  const world::World& world = rig.world();
  // Third person: every object of the default scene is in view and unoccluded.
  for (int o = 0; o < world.num_objects(); ++o) {
    const Eigen::Vector2d uv = vision::Project(frames[0].K, frames[0].world_T_cam, world.ObjectPose(o).translation());
    EXPECT_EQ(IdAt(frames[0], uv), world.ObjectEntityId(o)) << world.object_spec(o).name;
  }
  // Eye in hand: objects whose centre projects into the image and is not hidden by the
  // fingers; at least three of them at the ready pose.
  int checked = 0;
  const robots::CameraFrame& wrist = frames[1];
  for (int o = 0; o < world.num_objects(); ++o) {
    const Eigen::Vector3d p = world.ObjectPose(o).translation();
    const Eigen::Vector2d uv = vision::Project(wrist.K, wrist.world_T_cam, p);
    const uint16_t id = IdAt(wrist, uv);
    if (vision::Depth(wrist.world_T_cam, p) <= 0 || id == robots::kBackgroundId) continue;
    if (world.EntityById(id).kind == world::EntityKind::kRobotLink) continue;
    EXPECT_EQ(id, world.ObjectEntityId(o)) << world.object_spec(o).name;
    ++checked;
  }
  EXPECT_GE(checked, 3);
  // Ids are stable: table and robot links too.
  EXPECT_EQ(world.EntityById(1).name, "table");
  EXPECT_EQ(world.EntityById(world.RobotLinkEntityId(0)).name, "panda_link0");
}

TEST(SimCameras, EyeInHandViewMovesWithTheHand) {
  world::SceneConfig scene = DefaultScene();
  scene.objects = {Box("box", {0.05, 0.05, 0.05}, {0.45, 0.0, 0.025}, 0.0)};
  rig::SimRig rig(scene, 160, 90);
  const int hand = rig.world().robot().description().LinkIndex("panda_hand");
  auto capture = [&] { return rig.cameras().Capture()[1]; };
  const robots::CameraFrame before = capture();
  EXPECT_TRUE(before.world_T_cam.isApprox(rig.world().robot().LinkPose(hand) * rig.cameras().cameras()[1].mount_T_cam));

  robots::Vector7d q = robots::Vector7d(Eigen::VectorXd(robots::PandaReadyPose()));
  q[0] += 0.3;  // turn the base: the hand swings sideways
  rig.backend().CommandJoints(q);
  for (int i = 0; i < 480; ++i) rig.world().Step();
  const robots::CameraFrame after = capture();
  EXPECT_GT((after.world_T_cam.translation() - before.world_T_cam.translation()).norm(), 0.05);
  EXPECT_TRUE(after.world_T_cam.isApprox(rig.world().robot().LinkPose(hand) * rig.cameras().cameras()[1].mount_T_cam));
  // The box is where the moved camera's projection says it is, and not where it was.
  const Eigen::Vector3d box = rig.world().ObjectPose(0).translation() + Eigen::Vector3d(0, 0, 0.025);
  const Eigen::Vector2d uv_before = vision::Project(before.K, before.world_T_cam, box);
  const Eigen::Vector2d uv_after = vision::Project(after.K, after.world_T_cam, box);
  EXPECT_GT((uv_after - uv_before).norm(), 10.0);
  EXPECT_EQ(IdAt(before, uv_before), rig.world().ObjectEntityId(0));
  EXPECT_EQ(IdAt(after, uv_after), rig.world().ObjectEntityId(0));
}

}  // namespace
}  // namespace tts::sensors
