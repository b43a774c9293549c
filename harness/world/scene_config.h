#pragma once
// A scene file: the robot, the table, the objects on it and the camera rig, in YAML
// (scenarios/scenes/default.yaml is the documented example). Relative paths are relative to
// the data root (config::DataRoot()).

#include <string>
#include <vector>

#include "harness/world/world.h"
#include "robots/cameras/camera_spec.h"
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
  // The cameras (robots/cameras/camera_rig_yaml.h): the default rig unless the file changes it.
  std::vector<robots::CameraSpec> cameras = robots::DefaultCameraRig(1280, 720);
};

// Throws config::ConfigError naming the file, the key and what was expected.
SceneConfig LoadSceneConfig(const std::string& path);
// The physics file a scene file names (`physics:`, default harness/world/physics.yaml), resolved
// against the data root.
std::string ScenePhysicsPath(const std::string& scene_path);

}  // namespace tts::world
