#include "controllers/registry.h"

#include <map>
#include <stdexcept>

#include "controllers/expert/expert_controller.h"
#include "controllers/expert/expert_options.h"
#include "controllers/idle/idle_controller.h"
#include "controllers/scripted/tcp_square_controller.h"
#include "controllers/tts/oracle/planner_oracle_controller.h"
#include "controllers/tts/tts_controller.h"

namespace tts::controllers {
namespace {

const std::map<std::string, ControllerFactory>& Factories() {
  static const std::map<std::string, ControllerFactory> factories = {
      {"idle",
       [](const config::ConfigNode& settings) {
         // No settings: any key is refused rather than silently ignored.
         if (!settings.IsNull() && !settings.IsMap()) settings.Fail("a map of settings");
         if (settings.IsMap() && !settings.Keys().empty())
           throw config::ConfigError(settings.source() + ": controller 'idle' has no settings (got key '" +
                                     settings.Keys().front() + "')");
         return ConfiguredController{std::make_unique<IdleController>(), nlohmann::ordered_json::object()};
       }},
      {"expert",
       [](const config::ConfigNode& settings) {
         const expert::ExpertOptions options = expert::ReadExpertOptions(settings);
         return ConfiguredController{std::make_unique<expert::ExpertController>(options), config::DumpFields(options)};
       }},
      {"tcp_square",
       [](const config::ConfigNode& settings) {
         const TcpSquareOptions options = ReadTcpSquareOptions(settings);
         return ConfiguredController{std::make_unique<TcpSquareController>(options), config::DumpFields(options)};
       }},
      {"tts_planner_oracle",
       [](const config::ConfigNode& settings) {
         const oracle::PlannerOracleOptions options = oracle::ReadPlannerOracleOptions(settings);
         return ConfiguredController{std::make_unique<oracle::PlannerOracleController>(options),
                                     config::DumpFields(options)};
       }},
      {"tts",
       [](const config::ConfigNode& settings) {
         const tts_loop::TtsOptions options = tts_loop::ReadTtsOptions(settings);
         return ConfiguredController{std::make_unique<tts_loop::TtsController>(options), config::DumpFields(options)};
       }},
  };
  return factories;
}

}  // namespace

ConfiguredController MakeConfiguredController(const std::string& name, const ControllerConfigSource& source) {
  const auto& f = Factories();
  const auto it = f.find(name);
  if (it == f.end()) {
    std::string known;
    for (const auto& [n, _] : f) known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown controller '" + name + "' (known: " + known + ")");
  }
  return it->second(config::ConfigNode::LoadWithOverrides(source.file, source.overrides));
}

std::unique_ptr<Controller> MakeController(const std::string& name, const std::string& config_path) {
  return MakeConfiguredController(name, {config_path, {}}).controller;
}

std::vector<std::string> ControllerNames() {
  std::vector<std::string> names;
  for (const auto& [n, _] : Factories()) names.push_back(n);
  return names;
}

}  // namespace tts::controllers
