#pragma once
// The ceilings a scenario file must stay under, so that no file can make an episode run for
// ever or allocate without bound. Far above what any shipped setting uses; checked once, where
// the file is read (scenario_spec.cc), with an error naming the key. docs/scenarios.md lists them.

namespace tts::scenarios {

struct ScenarioLimits {
  double max_time_limit_s = 3600;  // an episode's time limit
  int max_count = 20;              // instances of one object entry, or frogs one effect adds/removes
  int max_objects = 60;            // objects an episode can hold (every count at its max + frogs added)
  int max_perturbations = 16;      // perturbations of one scenario
  int max_repeat = 100;            // firings of one perturbation
  int max_redraws = 10000;         // draws of a dsb task until one is solvable
  double max_workspace_m = 1.5;    // |x| and |y| of every position (the robot base at the origin)
  double max_scale_arm_m = 0.30;   // the scale's pivot-to-pan distance
};

inline constexpr ScenarioLimits kScenarioLimits{};

}  // namespace tts::scenarios
