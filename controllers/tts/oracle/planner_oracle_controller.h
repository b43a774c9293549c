#pragma once
// `tts_planner_oracle` (issue 11 item 8): TTS's task planner measured apart from any learned
// policy. The planner (controllers/tts/planner/task_planner.h) is non-privileged: it reads the
// Observation's frames, proprioception and instruction plus the perception stand-in's masks
// and labels, sees relations only through relation::RelationMonitor (only_ltp), and issues
// subgoal triplets. A privileged *oracle skill executor* carries each triplet out with the
// expert's motions (controllers/expert: the planner's triplet replaces the expert's task logic
// as the decision source; the geometry of where to put an object comes from the expert's
// logic, with the true state). A triplet that already holds in the true state is not
// executed again: the executor waits for the planner to perceive it. Marked privileged in every
// table, like the expert.

#include <memory>
#include <optional>

#include "controllers/controller.h"
#include "controllers/expert/expert_controller.h"
#include "controllers/tts/loop/planning_stack.h"
#include "controllers/tts/oracle/planner_oracle_options.h"

namespace tts::controllers::oracle {

class PlannerOracleController final : public Controller {
 public:
  // Loads the LTP checkpoint and the graphs (paths relative to the data root). Throws
  // std::runtime_error naming a file that cannot be loaded.
  explicit PlannerOracleController(const PlannerOracleOptions& options);

  ControllerSpecs specs() const override;
  void Reset(const EpisodeInfo& episode, const GroundTruth* ground_truth) override;
  Action Step(const Observation& observation, StepReport* report) override;

 private:
  PlannerOracleOptions options_;
  loop::PlanningStack planning_;
  std::unique_ptr<expert::ExpertController> executor_;
  std::optional<Triplet> subgoal_;  // what the executor carries out (the planner's)
};

}  // namespace tts::controllers::oracle
