#include "harness/rig/sim_rig.h"

namespace tts::rig {

robots::SimBackendOptions BackendOptions(const world::PhysicsConfig& physics) {
  robots::SimBackendOptions o;
  o.arm_kp = physics.arm_kp;
  o.arm_kd = physics.arm_kd;
  o.velocity_scale = physics.arm_velocity_scale;
  o.gripper_move_force_n = physics.gripper_move_force_n;
  return o;
}

SimRig::SimRig(const world::SceneConfig& scene, int camera_width, int camera_height)
    : world_(std::make_unique<world::World>(scene.world)) {
  for (const world::ObjectSpec& o : scene.objects) world_->AddObject(o);
  backend_ = std::make_unique<robots::SimRobotBackend>(&world_->robot(), BackendOptions(scene.world.physics));
  backend_->Reset(scene.initial_joints, scene.initial_gripper_width_m);
  world_->AddPreStepHook([b = backend_.get()](double dt) { b->Servo(dt); });
  cameras_ = std::make_unique<sensors::SimCameras>(
      world_.get(), sensors::DefaultCameras(camera_width > 0 ? camera_width : scene.camera_width,
                                            camera_height > 0 ? camera_height : scene.camera_height));
}

}  // namespace tts::rig
