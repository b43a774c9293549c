#include "harness/episode/resolved_config.h"

#include "common/config/data_path.h"
#include "common/config/text_file.h"
#include "common/config/text_hash.h"
#include "harness/world/scene_config.h"
#include "robots/cameras/camera_rig_yaml.h"

namespace tts::episode {

using nlohmann::ordered_json;

CameraSize EpisodeCameraSize(const scenarios::ScenarioSpec& spec, const controllers::ControllerSpecs& specs,
                             const RunOptions& options) {
  CameraSize size;
  size.width = options.camera_width > 0 ? options.camera_width
               : specs.camera_width > 0 ? specs.camera_width
                                        : spec.cameras.front().width;
  size.height = options.camera_height > 0 ? options.camera_height
                : specs.camera_height > 0 ? specs.camera_height
                                          : spec.cameras.front().height;
  return size;
}

ordered_json ResolvedConfig(const scenarios::ScenarioSpec& spec, const controllers::ControllerSpecs& specs,
                            const RunOptions& options) {
  const CameraSize size = EpisodeCameraSize(spec, specs, options);
  ordered_json config;
  config["scenario"] = {{"name", spec.name}, {"file", spec.source}, {"yaml", config::ReadTextFile(spec.source)}};
  config["embodiment"] = rig::ToString(options.embodiment);
  std::vector<robots::CameraSpec> cameras = spec.cameras;
  robots::SetOutputSize(&cameras, size.width, size.height);
  config["cameras"] = robots::CameraRigJson(cameras);
  // The scene and physics files as they were read (the scenario names the scene, the scene
  // its physics), so a record survives edited files and changed defaults.
  const std::string scene_path = config::ResolveDataPath(spec.scene);
  const std::string physics_path = world::ScenePhysicsPath(scene_path);
  config["scene"] = {{"file", spec.scene}, {"yaml", config::ReadTextFile(scene_path)}};
  config["physics"] = {{"file", physics_path}, {"yaml", config::ReadTextFile(physics_path)}};
  config["controller"] = {{"name", specs.name},
                          {"config_file", options.controller_config_path},
                          {"overrides", options.controller_overrides},
                          {"settings", options.controller_settings},
                          {"settings_hash", config::TextHash(options.controller_settings.dump())},
                          {"camera", {size.width, size.height}},
                          {"control_rate_hz", specs.control_rate_hz}};
  return config;
}

std::string ResolvedConfigHash(const scenarios::ScenarioSpec& spec, const controllers::ControllerSpecs& specs,
                               const RunOptions& options) {
  return config::TextHash(ResolvedConfig(spec, specs, options).dump());
}

}  // namespace tts::episode
