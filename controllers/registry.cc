#include "controllers/registry.h"

#include <map>
#include <stdexcept>

#include "controllers/expert/expert_controller.h"
#include "controllers/idle/idle_controller.h"

namespace tts::controllers {
namespace {

// For controllers without settings: a config file given anyway is refused rather than
// silently ignored.
void RequireNoConfig(const std::string& name, const std::string& config_path) {
  if (!config_path.empty())
    throw std::invalid_argument("controller '" + name + "' has no settings; leave out its config file ('" +
                                config_path + "')");
}

const std::map<std::string, ControllerFactory>& Factories() {
  static const std::map<std::string, ControllerFactory> factories = {
      {"idle",
       [](const std::string& config) {
         RequireNoConfig("idle", config);
         return std::make_unique<IdleController>();
       }},
      {"expert",
       [](const std::string& config) {
         RequireNoConfig("expert", config);
         return std::make_unique<expert::ExpertController>();
       }},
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
