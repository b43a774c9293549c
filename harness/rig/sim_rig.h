#pragma once
// Everything one simulated episode runs on, built from a scene: the world with its objects,
// the robot backend servoed at every physics step, and the two cameras.

#include <memory>

#include "harness/sensors/sim_cameras.h"
#include "harness/world/scene_config.h"
#include "harness/world/world.h"
#include "robots/sim/sim_robot_backend.h"

namespace tts::rig {

class SimRig {
 public:
  // Cameras at the scene's resolution unless width/height > 0 are given.
  explicit SimRig(const world::SceneConfig& scene, int camera_width = 0, int camera_height = 0);

  world::World& world() { return *world_; }
  robots::SimRobotBackend& backend() { return *backend_; }
  sensors::SimCameras& cameras() { return *cameras_; }

 private:
  std::unique_ptr<world::World> world_;
  std::unique_ptr<robots::SimRobotBackend> backend_;
  std::unique_ptr<sensors::SimCameras> cameras_;
};

// The backend options a physics config asks for.
robots::SimBackendOptions BackendOptions(const world::PhysicsConfig& physics);

}  // namespace tts::rig
