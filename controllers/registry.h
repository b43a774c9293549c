#pragma once
// Controllers by name. Each controller registers a factory that reads its settings from a
// strict YAML config (common/config/fields.h: unknown keys refused) and gives the controller
// together with its effective settings, every default filled in, for the result record.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/config/yaml_config.h"
#include "controllers/controller.h"

namespace tts::controllers {

// Where a controller's settings come from: a YAML file (empty: the defaults) and
// command-line overrides "key.path=value" (tts eval/run --set) applied on top.
struct ControllerConfigSource {
  std::string file;
  std::vector<std::string> overrides;
};

struct ConfiguredController {
  std::unique_ptr<Controller> controller;
  nlohmann::ordered_json settings = nlohmann::ordered_json::object();  // as applied, all defaults filled in
};

using ControllerFactory = std::function<ConfiguredController(const config::ConfigNode& settings)>;

// Throws std::invalid_argument listing the known names if `name` is unknown, and
// config::ConfigError for a bad file, override or setting (naming the source and the key).
ConfiguredController MakeConfiguredController(const std::string& name, const ControllerConfigSource& source);
// The same without overrides, the controller alone.
std::unique_ptr<Controller> MakeController(const std::string& name, const std::string& config_path);
std::vector<std::string> ControllerNames();

}  // namespace tts::controllers
