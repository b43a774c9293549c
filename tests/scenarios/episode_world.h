#pragma once
// Test helper: the world of a Task's episode with the arm servoed at its initial pose (an
// unpowered arm would fold onto the table), built by the task.

#include <string>

#include "harness/config/data_path.h"
#include "harness/world/world.h"
#include "robots/sim/sim_robot_backend.h"
#include "scenarios/scenario_spec.h"
#include "scenarios/task.h"

namespace tts::scenarios::testing {

inline ScenarioSpec Setting(const std::string& name) {
  return LoadScenario("scenarios/settings/" + name + ".yaml");
}

struct EpisodeWorld {
  world::World world;
  robots::SimRobotBackend backend;
  // With build = false the task's objects are not added (hand-built states).
  explicit EpisodeWorld(Task* task, bool build = true)
      : world(task->scene().world), backend(&world.robot()) {
    backend.Reset(task->scene().initial_joints, task->scene().initial_gripper_width_m);
    world.AddPreStepHook([this](double dt) { backend.Servo(dt); });
    if (build) task->Build(&world);
  }
  void Simulate(double seconds) {
    const double end = world.time_s() + seconds;
    while (world.time_s() < end - 1e-9) world.Step();
  }
};

}  // namespace tts::scenarios::testing
