#pragma once
// An episode's resolved config: everything besides the seed that decides what it does — the
// scenario, scene and physics files as they are now, the camera rig at the size the episode
// renders, the embodiment and the controller's effective settings. Its hash is the result
// record's config_hash; a sweep compares it with stored results before counting them done,
// and a report refuses to pool results of different hashes.

#include <nlohmann/json.hpp>

#include "controllers/controller.h"
#include "harness/episode/episode_runner.h"
#include "scenarios/scenario_spec.h"

namespace tts::episode {

struct CameraSize {
  int width = 0, height = 0;
};

// The run's camera size if given, else the controller's, else the scenario's rig's.
CameraSize EpisodeCameraSize(const scenarios::ScenarioSpec& spec, const controllers::ControllerSpecs& specs,
                             const RunOptions& options);

// Throws config::ConfigError if one of the files cannot be read.
nlohmann::ordered_json ResolvedConfig(const scenarios::ScenarioSpec& spec, const controllers::ControllerSpecs& specs,
                                      const RunOptions& options);

// The hash a record of this episode carries (config_hash).
std::string ResolvedConfigHash(const scenarios::ScenarioSpec& spec, const controllers::ControllerSpecs& specs,
                               const RunOptions& options);

}  // namespace tts::episode
