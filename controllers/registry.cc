#include "controllers/registry.h"

#include <map>
#include <stdexcept>

#include "controllers/expert/expert_controller.h"
#include "controllers/idle/idle_controller.h"

namespace tts::controllers {
namespace {

const std::map<std::string, ControllerFactory>& Factories() {
  static const std::map<std::string, ControllerFactory> factories = {
      {"idle", [](const std::string&) { return std::make_unique<IdleController>(); }},
      // The expert has no config keys yet: a config file is accepted and ignored.
      {"expert", [](const std::string&) { return std::make_unique<expert::ExpertController>(); }},
  };
  return factories;
}

}  // namespace

std::unique_ptr<Controller> MakeController(const std::string& name, const std::string& config_path) {
  const auto& f = Factories();
  const auto it = f.find(name);
  if (it == f.end()) {
    std::string known;
    for (const auto& [n, _] : f) known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown controller '" + name + "' (known: " + known + ")");
  }
  return it->second(config_path);
}

std::vector<std::string> ControllerNames() {
  std::vector<std::string> names;
  for (const auto& [n, _] : Factories()) names.push_back(n);
  return names;
}

}  // namespace tts::controllers
