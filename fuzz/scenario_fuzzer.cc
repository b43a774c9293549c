// libFuzzer target: scenario YAML text -> ScenarioSpec (scenarios::ParseScenario), the parser
// behind every --scenario. A refusal is a config::ConfigError; anything else (a crash, a
// sanitizer report, another exception, a hang, a runaway allocation) is a finding.

#include <cstddef>
#include <cstdint>
#include <string>

#include "common/config/yaml_config.h"
#include "scenarios/scenario_spec.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const tts::scenarios::ScenarioSpec spec = tts::scenarios::ParseScenario(text, "fuzz.yaml");
    // What an episode asks of a parsed spec first: its seeds and its object templates.
    for (int episode = 0; episode < 3; ++episode) (void)spec.EpisodeSeed(episode);
    for (const auto& object : spec.objects) (void)spec.Object(object.name);
  } catch (const tts::config::ConfigError&) {
  }
  return 0;
}
