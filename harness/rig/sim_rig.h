#pragma once
// Everything one simulated episode runs on, built from a scene: the world with its objects,
// the robot backend servoed at every physics step, and the two cameras. The embodiment picks
// what acts: the scene's robot (the Panda), or the human hand at the robot's base pose,
// starting at the TCP pose of the scene's joints (embodiment.h).

#include <memory>

#include "harness/rig/embodiment.h"
#include "harness/sensors/sim_cameras.h"
#include "harness/world/scene_config.h"
#include "harness/world/world.h"
#include "robots/sim/sim_backend.h"
#include "robots/sim/sim_robot_backend.h"

namespace tts::rig {

class SimRig {
 public:
  // The scene's camera rig, at the rig's output size unless width/height > 0 are given.
  explicit SimRig(const world::SceneConfig& scene, int camera_width = 0, int camera_height = 0,
                  Embodiment embodiment = Embodiment::kRobot);

  world::World& world() { return *world_; }
  // The Panda's SimRobotBackend, or the hand's HumanHandBackend (whose q is a ghost Panda's).
  robots::SimBackend& backend() { return *backend_; }
  sensors::SimCameras& cameras() { return *cameras_; }
  Embodiment embodiment() const { return embodiment_; }

 private:
  Embodiment embodiment_;
  std::unique_ptr<world::World> world_;
  std::unique_ptr<robots::SimBackend> backend_;
  std::unique_ptr<sensors::SimCameras> cameras_;
};

// The backend options a physics config asks for.
robots::SimBackendOptions BackendOptions(const world::PhysicsConfig& physics);

// The world of a scene for an embodiment: the scene's own for the robot; for the human, the
// hand (robots/human_hand/hand.urdf) in the robot's place, its hand links, and the scene's
// robot as the ghost arm the ground truth checks.
world::WorldConfig EmbodiedWorldConfig(const world::WorldConfig& scene_world, Embodiment embodiment);

}  // namespace tts::rig
