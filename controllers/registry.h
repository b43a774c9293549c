#pragma once
// Controllers by name. Each controller registers a factory that takes its YAML config file
// (empty: the defaults) and throws config::ConfigError on a bad one.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "controllers/controller.h"

namespace tts::controllers {

using ControllerFactory = std::function<std::unique_ptr<Controller>(const std::string& config_path)>;

// Throws std::invalid_argument listing the known names if `name` is unknown.
std::unique_ptr<Controller> MakeController(const std::string& name, const std::string& config_path);
std::vector<std::string> ControllerNames();

}  // namespace tts::controllers
