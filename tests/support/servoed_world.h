#pragma once
// Test helper: a world whose arm is servoed by the simulation backend at every physics step,
// so it holds its pose (an unpowered arm would fold onto the table) and takes commands; and
// the same with the human hand in the Panda's place (its backend driving a ghost Panda).

#include "harness/config/data_path.h"
#include "harness/world/world.h"
#include "robots/sim/human_hand_backend.h"
#include "robots/sim/sim_robot_backend.h"
#include "robots/urdf_parser.h"

namespace tts::testing {

// The project's physics settings and the Panda, nothing on the table.
inline world::WorldConfig DefaultWorldConfig() {
  world::WorldConfig c;
  c.physics = world::LoadPhysicsConfig(config::ResolveDataPath("harness/config/physics.yaml"));
  c.robot_urdf = config::ResolveDataPath("robots/franka_panda/panda.urdf");
  return c;
}

struct ServoedWorld {
  world::World world;
  robots::SimRobotBackend backend;

  explicit ServoedWorld(const world::WorldConfig& config = DefaultWorldConfig())
      : world(config), backend(&world.robot()) {
    world.AddPreStepHook([this](double dt) { backend.Servo(dt); });
  }
  ServoedWorld(const ServoedWorld&) = delete;
  ServoedWorld& operator=(const ServoedWorld&) = delete;

  void Simulate(double seconds) {
    const double end = world.time_s() + seconds;
    while (world.time_s() < end - 1e-9) world.Step();
  }
};

// The project's physics settings and the human hand, nothing on the table.
inline world::WorldConfig HumanHandWorldConfig() {
  world::WorldConfig c = DefaultWorldConfig();
  c.ghost_arm_urdf = c.robot_urdf;
  c.robot_urdf = config::ResolveDataPath("robots/human_hand/hand.urdf");
  c.hand_links = world::HumanHandLinks();
  return c;
}

struct ServoedHandWorld {
  world::World world;
  robots::HumanHandBackend backend;

  explicit ServoedHandWorld(const world::WorldConfig& config = HumanHandWorldConfig())
      : world(config), backend(&world.robot(), robots::LoadUrdfFile(config.ghost_arm_urdf)) {
    world.AddPreStepHook([this](double dt) { backend.Servo(dt); });
  }
  ServoedHandWorld(const ServoedHandWorld&) = delete;
  ServoedHandWorld& operator=(const ServoedHandWorld&) = delete;

  void Simulate(double seconds) {
    const double end = world.time_s() + seconds;
    while (world.time_s() < end - 1e-9) world.Step();
  }
};

}  // namespace tts::testing
