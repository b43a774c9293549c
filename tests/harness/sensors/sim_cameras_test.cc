// The simulated cameras against geometry computed by hand: depth where a known box's top face
// projects, the segmentation id at every visible object's centre, the wrist camera riding on
// the hand.

#include "harness/sensors/sim_cameras.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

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

std::string Slurp(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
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

// Cameras as data: moving the third-person camera in the scene YAML moves the image as the
// camera model says (a known box's top centre lands on its projected pixel, and elsewhere than
// with the default pose), and every output size keeps square pixels.
TEST(SimCameras, ACameraMovedInYamlSeesTheSceneFromThere) {
  const std::string dir = (std::filesystem::temp_directory_path() / "tts_sim_cameras_yaml").string();
  std::filesystem::create_directories(dir);
  const std::string text = Slurp(config::ResolveDataPath("scenarios/scenes/default.yaml"));
  const std::string moved = dir + "/moved.yaml";
  {
    std::ofstream f(moved);
    // Absolute paths, as the copy lives elsewhere.
    std::string t = text;
    for (const std::string& rel :
         {std::string("harness/world/physics.yaml"), std::string("robots/franka_panda/panda.urdf")})
      t.replace(t.find(rel), rel.size(), config::ResolveDataPath(rel));
    t.replace(t.find("cameras:"), std::string("cameras:").size(),
              "cameras:\n  rig:\n    - {name: third_person, pose: {position: [0.45, -0.6, 0.4], look_at: [0.45, "
              "0.0, 0.05]}}\n  ignored_by_this_test:");
    t.replace(t.find("  ignored_by_this_test:"), std::string("  ignored_by_this_test:").size(), "");
    f << t;
  }
  world::SceneConfig scene = world::LoadSceneConfig(moved);
  world::SceneConfig original = DefaultScene();
  const world::ObjectSpec box = Box("box", {0.06, 0.06, 0.06}, {0.45, 0.0, 0.03}, 0.0);
  scene.objects = {box};
  original.objects = {box};
  rig::SimRig a(scene, 128, 128), b(original, 128, 128);
  const robots::CameraFrame fa = a.cameras().Capture()[0];
  const robots::CameraFrame fb = b.cameras().Capture()[0];
  EXPECT_TRUE(fa.world_T_cam.translation().isApprox(Eigen::Vector3d(0.45, -0.6, 0.4)));
  EXPECT_DOUBLE_EQ(fa.K.fx, fa.K.fy);
  const Eigen::Vector3d top(0.45, 0.0, 0.06);
  const Eigen::Vector2d uv_a = vision::Project(fa.K, fa.world_T_cam, top);
  const Eigen::Vector2d uv_b = vision::Project(fb.K, fb.world_T_cam, top);
  // From the side at the box's height the top face's centre is near the image centre.
  EXPECT_NEAR(uv_a.x(), 64.0, 2.0);
  EXPECT_GT((uv_a - uv_b).norm(), 5.0);
  EXPECT_EQ(IdAt(fa, uv_a), a.world().ObjectEntityId(0));
  EXPECT_EQ(IdAt(fb, uv_b), b.world().ObjectEntityId(0));
  EXPECT_NEAR(fa.depth_m.at(static_cast<int>(uv_a.x()), static_cast<int>(uv_a.y() + 2)),
              vision::Depth(fa.world_T_cam, Eigen::Vector3d(0.45, -0.03, 0.05)), 0.03);
  std::filesystem::remove_all(dir);
}

TEST(SimCameras, NoiseIsOffByDefaultAndDrawnFromTheSeed) {
  world::SceneConfig scene = DefaultScene();
  auto capture = [&](const robots::CameraNoise& noise, uint64_t seed) {
    world::SceneConfig s = scene;
    for (robots::CameraSpec& c : s.cameras) c.noise = noise;
    rig::SimRig rig(s, 64, 64);
    rig.cameras().SeedNoise(seed);
    return rig.cameras().Capture()[0];
  };
  const robots::CameraFrame clean = capture({}, 1), clean_other_seed = capture({}, 2);
  EXPECT_EQ(clean.rgb.data, clean_other_seed.rgb.data);
  EXPECT_EQ(clean.depth_m.data, clean_other_seed.depth_m.data);
  robots::CameraNoise noise;
  noise.rgb_std = 3.0;
  noise.depth_std_per_m2 = 0.003;
  noise.depth_edge_hole_probability = 0.5;
  const robots::CameraFrame n1 = capture(noise, 7), n1_again = capture(noise, 7), n2 = capture(noise, 8);
  EXPECT_EQ(n1.rgb.data, n1_again.rgb.data);
  EXPECT_EQ(n1.depth_m.data, n1_again.depth_m.data);
  EXPECT_NE(n1.rgb.data, n2.rgb.data);
  EXPECT_NE(n1.rgb.data, clean.rgb.data);
  // Depth noise of about k z² around the clean depth, and holes only where there was an edge.
  double sum_sq = 0, sum_z4 = 0;
  int holes = 0, n = 0;
  for (size_t i = 0; i < clean.depth_m.data.size(); ++i) {
    const float z = clean.depth_m.data[i], zn = n1.depth_m.data[i];
    if (z <= 0) continue;
    if (zn == 0.0f) {
      ++holes;
      continue;
    }
    sum_sq += (zn - z) * (zn - z);
    sum_z4 += static_cast<double>(z) * z * z * z;
    ++n;
  }
  ASSERT_GT(n, 1000);
  EXPECT_NEAR(std::sqrt(sum_sq / sum_z4), noise.depth_std_per_m2, 0.0006);
  EXPECT_GT(holes, 0);
  EXPECT_LT(holes, n / 4);
}

}  // namespace
}  // namespace tts::sensors
