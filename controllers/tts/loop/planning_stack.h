#pragma once
// TTS's task-planning side as one piece, run by every controller built on it (`tts` with the
// learned policy, `tts_planner_oracle` with the privileged executor): perception (the stand-in's
// masks and nouns), the relation monitor every check_every_steps steps, and the graph-guarded
// planner with its guards and replanning (planner/task_planner.h). Non-privileged: it reads the
// Observation only. Step() returns the subgoal to pursue now (or none).

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "controllers/controller.h"
#include "controllers/tts/loop/planning_options.h"
#include "controllers/tts/perception/perception_stand_in.h"
#include "controllers/tts/planner/relation_table.h"
#include "controllers/tts/planner/task_planner.h"
#include "controllers/tts/planner/temporal_graph.h"
#include "controllers/tts/relation/relation_monitor.h"

namespace tts::controllers::loop {

class PlanningStack {
 public:
  // Loads the LTP / verifier checkpoints and the graphs the options name (paths relative to the
  // data root). Throws std::runtime_error naming a file that cannot be loaded.
  explicit PlanningStack(const PlanningOptions& options);

  void Reset(uint64_t episode_seed);
  // One control step: starts the planner at the first step (parsing the instruction), checks
  // relations every check_every_steps steps (or advances the timer variant) and updates the
  // subgoal. Events go into `report`; a failure to start (an instruction the grammar cannot
  // read) sets report->declare_failure.
  void Step(const Observation& obs, StepReport* report);

  const std::optional<Triplet>& subgoal() const { return subgoal_; }
  bool failed() const { return failed_; }
  // Whether the planner perceives the whole goal holding (and has dropped its subgoal).
  bool goal_holds() const { return planner_ && planner_->goal_perceived(); }
  // The perceived instances of this step's views (perceived once per step, for every user).
  const std::vector<std::vector<perception::InstanceView>>& instances() const { return instances_; }
  // The relation of (subject, object) at the last check, -1 if it was not perceived.
  int RelationCode(const std::string& subject, const std::string& object) const;

 private:
  void Start(const Observation& obs, StepReport* report);
  void Check(const Observation& obs, StepReport* report);
  void TimerStep(const Observation& obs, StepReport* report);

  PlanningOptions options_;
  std::map<std::string, planner::TemporalGraph> graphs_;  // by family: dsb, ss, dpp
  std::unique_ptr<relation::RelationMonitor> monitor_;
  std::unique_ptr<perception::PerceptionStandIn> perception_;
  std::unique_ptr<planner::TaskPlanner> planner_;
  std::vector<std::vector<perception::InstanceView>> instances_;
  std::map<std::pair<std::string, std::string>, int> relations_;
  std::optional<Triplet> subgoal_;
  bool started_ = false;
  bool failed_ = false;
  long steps_ = 0;
  // Variant timer.
  std::vector<Triplet> timer_plan_;
  double timer_start_s_ = 0;
};

}  // namespace tts::controllers::loop
