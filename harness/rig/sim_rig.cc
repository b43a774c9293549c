#include "harness/rig/sim_rig.h"

#include "common/config/data_path.h"
#include "robots/sim/human_hand_backend.h"
#include "robots/urdf_parser.h"

namespace tts::rig {

robots::SimBackendOptions BackendOptions(const world::PhysicsConfig& physics) {
  robots::SimBackendOptions o;
  o.arm_kp = physics.arm_kp;
  o.arm_kd = physics.arm_kd;
  o.velocity_scale = physics.arm_velocity_scale;
  o.gripper.move_force_n = physics.gripper_move_force_n;
  return o;
}

world::WorldConfig EmbodiedWorldConfig(const world::WorldConfig& scene_world, Embodiment embodiment) {
  world::WorldConfig c = scene_world;
  if (embodiment == Embodiment::kHuman) {
    c.ghost_arm_urdf = scene_world.robot_urdf;
    c.ghost_arm_hand_links = scene_world.hand_links;
    c.robot_urdf = config::ResolveDataPath("robots/human_hand/hand.urdf");
    c.hand_links = world::HumanHandLinks();
  }
  return c;
}

SimRig::SimRig(const world::SceneConfig& scene, int camera_width, int camera_height, Embodiment embodiment)
    : embodiment_(embodiment), world_(std::make_unique<world::World>(EmbodiedWorldConfig(scene.world, embodiment))) {
  for (const world::ObjectSpec& o : scene.objects) world_->AddObject(o);
  const world::PhysicsConfig& physics = scene.world.physics;
  if (embodiment == Embodiment::kHuman) {
    robots::HumanHandOptions options;
    options.gripper.move_force_n = physics.gripper_move_force_n;
    backend_ = std::make_unique<robots::HumanHandBackend>(
        &world_->robot(), robots::LoadUrdfFile(world_->config().ghost_arm_urdf), options);
  } else {
    backend_ = std::make_unique<robots::SimRobotBackend>(&world_->robot(), BackendOptions(physics));
  }
  backend_->Reset(scene.initial_joints, scene.initial_gripper_width_m);
  world_->AddPreStepHook([b = backend_.get()](double dt) { b->Servo(dt); });
  std::vector<robots::CameraSpec> cameras = scene.cameras;
  if (!cameras.empty() && (camera_width > 0 || camera_height > 0))
    robots::SetOutputSize(&cameras, camera_width > 0 ? camera_width : cameras.front().width,
                          camera_height > 0 ? camera_height : cameras.front().height);
  cameras_ = std::make_unique<sensors::SimCameras>(world_.get(), std::move(cameras));
}

}  // namespace tts::rig
