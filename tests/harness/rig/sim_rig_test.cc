// The simulation rig per embodiment: the robot rig is the scene's Panda; the human rig puts
// the hand at the Panda's ready TCP with the scene's opening, its wrist camera where the
// Panda's is relative to the TCP, and the hand shows in the images, skin-coloured.
//
// Set TTS_TEST_IMAGES_DIR to a directory to also get the rendered views as PNGs there.

#include "harness/rig/sim_rig.h"

#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "common/config/data_path.h"
#include "harness/sensors/png_io.h"
#include "robots/bullet/bullet_robot.h"
#include "robots/sim/human_hand_backend.h"

namespace tts::rig {
namespace {

world::SceneConfig DefaultScene() {
  return world::LoadSceneConfig(config::ResolveDataPath("scenarios/scenes/default.yaml"));
}

void MaybeWrite(const std::vector<robots::CameraFrame>& frames, const std::string& prefix) {
  const char* dir = std::getenv("TTS_TEST_IMAGES_DIR");
  if (!dir || !*dir) return;
  for (const robots::CameraFrame& f : frames)
    sensors::WritePng(std::string(dir) + "/" + prefix + "_" + f.name + ".png", f.rgb);
}

TEST(Embodiment, NamesRoundTrip) {
  EXPECT_EQ(ToString(Embodiment::kRobot), "robot");
  EXPECT_EQ(ToString(Embodiment::kHuman), "human");
  EXPECT_EQ(EmbodimentFromString("human"), Embodiment::kHuman);
  EXPECT_EQ(EmbodimentFromString("robot"), Embodiment::kRobot);
  EXPECT_THROW(EmbodimentFromString("Human"), std::invalid_argument);
}

TEST(SimRig, RobotEmbodimentIsTheScenesPanda) {
  SimRig rig(DefaultScene(), 64, 36);
  EXPECT_EQ(rig.embodiment(), Embodiment::kRobot);
  EXPECT_NE(dynamic_cast<robots::SimRobotBackend*>(&rig.backend()), nullptr);
  EXPECT_EQ(rig.world().robot().description().name, "franka_panda");
  EXPECT_TRUE(rig.world().config().ghost_arm_urdf.empty());
  EXPECT_EQ(rig.cameras().cameras()[1].mount, robots::kHandMount);
}

TEST(SimRig, HumanEmbodimentPutsTheHandAtTheReadyPosesTcp) {
  const world::SceneConfig scene = DefaultScene();
  SimRig robot(scene, 64, 36);
  SimRig human(scene, 64, 36, Embodiment::kHuman);
  EXPECT_NE(dynamic_cast<robots::HumanHandBackend*>(&human.backend()), nullptr);
  EXPECT_EQ(human.world().robot().description().name, "human_hand");
  const robots::RobotState r = robot.backend().ReadState(), h = human.backend().ReadState();
  EXPECT_LT((r.base_T_tcp.translation() - h.base_T_tcp.translation()).norm(), 1e-9);
  EXPECT_LT((r.q - h.q).norm(), 1e-9) << "the ghost starts at the scene's joints";
  EXPECT_NEAR(h.gripper_width_m, scene.initial_gripper_width_m, 1e-9);
  // The TCP link is where the backend says, in the world.
  const int tcp = human.world().robot().description().LinkIndex("hand_tcp");
  const Eigen::Isometry3d world_T_tcp = human.world().config().world_T_robot_base * h.base_T_tcp;
  EXPECT_LT((human.world().robot().LinkPose(tcp).translation() - world_T_tcp.translation()).norm(), 1e-9);
  // The eye-in-hand camera sits where the Panda's does relative to the TCP.
  const Eigen::Isometry3d robot_tcp_T_cam =
      (robot.world().config().world_T_robot_base * r.base_T_tcp).inverse() * robot.cameras().CameraPose(1);
  const Eigen::Isometry3d human_tcp_T_cam = world_T_tcp.inverse() * human.cameras().CameraPose(1);
  EXPECT_TRUE(robot_tcp_T_cam.isApprox(human_tcp_T_cam, 1e-9));
}

// Hand pixels in both views, and their colour: mostly skin (red over green over blue, not
// the Franka's white and grey; the rest is the sleeve and shadow).
TEST(SimRig, TheHandShowsSkinColouredInBothViews) {
  SimRig rig(DefaultScene(), 320, 180, Embodiment::kHuman);
  rig.cameras().SetSegmentation(true);
  const std::vector<robots::CameraFrame> frames = rig.cameras().Capture();
  MaybeWrite(frames, "human_rest");
  const world::World& w = rig.world();
  for (const robots::CameraFrame& f : frames) {
    int count = 0, skin = 0;
    for (int v = 0; v < f.rgb.height; ++v)
      for (int u = 0; u < f.rgb.width; ++u) {
        const uint16_t id = f.segmentation.at(u, v);
        if (id == robots::kBackgroundId || w.EntityById(id).kind != world::EntityKind::kRobotLink) continue;
        ++count;
        const int r = f.rgb.at(u, v, 0), g = f.rgb.at(u, v, 1), b = f.rgb.at(u, v, 2);
        skin += r > g + 10 && g > b + 5;
      }
    ASSERT_GT(count, 50) << f.name << ": the hand is not in view";
    EXPECT_GT(skin, 0.6 * count) << f.name << ": " << skin << " of " << count << " hand pixels are skin-toned";
  }
}

}  // namespace
}  // namespace tts::rig
