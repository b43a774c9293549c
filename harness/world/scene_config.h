#pragma once
// A scene file: the robot, the table, the objects on it and the cameras' resolution, in YAML
// (scenarios/scenes/default.yaml is the documented example). Relative paths are relative to
// the data root (config::DataRoot()).

#include <string>
#include <vector>

#include "harness/world/world.h"
#include "robots/robot_backend.h"

namespace tts::world {

struct SceneConfig {
  WorldConfig world;
  std::vector<ObjectSpec> objects;
  robots::Vector7d initial_joints = robots::Vector7d::Zero();
  double initial_gripper_width_m = 0.08;
  int camera_width = 1280;
  int camera_height = 720;
};

// Throws config::ConfigError naming the file, the key and what was expected.
SceneConfig LoadSceneConfig(const std::string& path);

}  // namespace tts::world
