#pragma once
// Test helper: the world of a Task's episode with the arm servoed at its initial pose (an
// unpowered arm would fold onto the table), built by the task.

#include <string>

#include "scenarios/scenario_spec.h"
#include "scenarios/task.h"
#include "tests/support/servoed_world.h"

namespace tts::scenarios::testing {

inline ScenarioSpec Setting(const std::string& name) { return LoadScenario("scenarios/settings/" + name + ".yaml"); }

struct EpisodeWorld : tts::testing::ServoedWorld {
  // With build = false the task's objects are not added (hand-built states).
  explicit EpisodeWorld(Task* task, bool build = true) : ServoedWorld(task->scene().world) {
    backend.Reset(task->scene().initial_joints, task->scene().initial_gripper_width_m);
    if (build) task->Build(&world);
  }
};

}  // namespace tts::scenarios::testing
