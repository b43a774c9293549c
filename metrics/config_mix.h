#pragma once
// Results that must not be pooled: a table cell (controller, scenario) whose episodes carry
// more than one resolved-config hash (the scenario, scene, physics, cameras or controller
// settings changed between runs). Error results of crashed workers carry no config and are
// left out.

#include <string>
#include <vector>

#include "metrics/result_record.h"

namespace tts::metrics {

// One line per mixed cell: "controller on scenario: 12 episodes of config a1b2..., 8 of c3d4...".
std::vector<std::string> MixedConfigCells(const std::vector<ResultRecord>& records);

}  // namespace tts::metrics
