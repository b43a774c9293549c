#pragma once
// Test helper: a world whose arm is servoed by the simulation backend at every physics step,
// so it holds its pose (an unpowered arm would fold onto the table) and takes commands; and
// the same with the human hand in the Panda's place (its backend driving a ghost Panda).

#include <utility>

#include "common/config/data_path.h"
#include "harness/world/world.h"
#include "robots/sim/human_hand_backend.h"
#include "robots/sim/sim_robot_backend.h"
#include "robots/urdf_parser.h"

namespace tts::testing {

// The project's physics settings and the Panda, nothing on the table.
inline world::WorldConfig DefaultWorldConfig() {
  world::WorldConfig c;
  c.physics = world::LoadPhysicsConfig(config::ResolveDataPath("harness/world/physics.yaml"));
  c.robot_urdf = config::ResolveDataPath("robots/franka_panda/panda.urdf");
  return c;
}

// A world whose robot is servoed by `Backend` at every physics step; Backend is built from
// the world's robot and `backend_args`.
template <typename Backend>
struct ServoedRig {
  world::World world;
  Backend backend;

  template <typename... BackendArgs>
  explicit ServoedRig(const world::WorldConfig& config, BackendArgs&&... backend_args)
      : world(config), backend(&world.robot(), std::forward<BackendArgs>(backend_args)...) {
    world.AddPreStepHook([this](double dt) { backend.Servo(dt); });
  }
  ServoedRig(const ServoedRig&) = delete;
  ServoedRig& operator=(const ServoedRig&) = delete;

  void Simulate(double seconds) {
    const double end = world.time_s() + seconds;
    while (world.time_s() < end - 1e-9) world.Step();
  }
};

struct ServoedWorld : ServoedRig<robots::SimRobotBackend> {
  explicit ServoedWorld(const world::WorldConfig& config = DefaultWorldConfig()) : ServoedRig(config) {}
};

// The project's physics settings and the human hand, nothing on the table.
inline world::WorldConfig HumanHandWorldConfig() {
  world::WorldConfig c = DefaultWorldConfig();
  c.ghost_arm_urdf = c.robot_urdf;
  c.robot_urdf = config::ResolveDataPath("robots/human_hand/hand.urdf");
  c.hand_links = world::HumanHandLinks();
  return c;
}

struct ServoedHandWorld : ServoedRig<robots::HumanHandBackend> {
  explicit ServoedHandWorld(const world::WorldConfig& config = HumanHandWorldConfig())
      : ServoedRig(config, robots::LoadUrdfFile(config.ghost_arm_urdf)) {}
};

}  // namespace tts::testing
