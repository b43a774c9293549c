#pragma once
// A scene file: the robot, the table, the objects on it and the cameras' resolution, in YAML
// (scenarios/scenes/default.yaml is the documented example). Relative paths are relative to
// the data root (config::DataRoot()).

#include <string>
#include <vector>

#include "harness/world/world.h"
#include "robots/robot_backend.h"

namespace tts::config {
class ConfigNode;
}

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

// Reads a `cameras: {width, height}` map (each in [8, 4096] px) into width and height,
// keeping the values given for absent keys.
void ReadCameraSize(const config::ConfigNode& cameras, int* width, int* height);

}  // namespace tts::world
