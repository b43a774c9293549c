#pragma once
// A scenario file in one line of plain words: what an episode of it draws and which
// perturbations it scripts, as docs/scenarios.md's table of settings shows it (a test keeps
// that table equal to these lines, so the docs cannot drift from the files).

#include <string>

#include "scenarios/scenario_spec.h"

namespace tts::scenarios {

// E.g. "3–4 frogs (0.02–0.03 kg each), the weights' masses, placements; more_frogs: 2 frogs
// added at 6 s; fewer_frogs: 2 frogs removed when 1 weight is in right_pan".
std::string ScenarioSummary(const ScenarioSpec& spec);

// The row of docs/scenarios.md's table: "| `dsb_seen.yaml` | scale balancing | <summary> |".
std::string ScenarioTableRow(const ScenarioSpec& spec);

}  // namespace tts::scenarios
