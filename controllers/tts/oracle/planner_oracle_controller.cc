#include "controllers/tts/oracle/planner_oracle_controller.h"

#include "common/relations/vocabulary.h"
#include "controllers/expert/scene_geometry.h"
#include "controllers/ground_truth.h"

namespace tts::controllers::oracle {
namespace {

namespace rel = relations;

// The executor's decision source: the planner's current triplet. Where a held object goes is
// the expert's logic for the goal's shape (privileged geometry); its own choices are dropped.
class OracleSkillLogic final : public expert::TaskLogic {
 public:
  OracleSkillLogic(const std::vector<Triplet>& goal, const std::optional<Triplet>* subgoal)
      : inner_(expert::MakeTaskLogic(goal)), subgoal_(subgoal) {}

  std::optional<expert::MoveDecision> Next(const GroundTruth& truth, double t_s) override {
    inner_->Next(truth, t_s);  // keeps the geometry logic's view of the scene current
    inner_->TakeEvents();
    if (!*subgoal_) return std::nullopt;
    const Triplet& s = **subgoal_;
    if (expert::HasTriplet(truth.Relations(), s)) return std::nullopt;  // done: the planner is to see it
    const std::string destination = s.relation == rel::kApart ? std::string() : s.object;
    return expert::MoveDecision{s.subject, destination, "carry out the planner's " + s.ToString()};
  }
  std::optional<expert::PlaceTarget> Place(const GroundTruth& truth, const expert::MoveDecision& d) override {
    return inner_->Place(truth, d);
  }

 private:
  std::unique_ptr<expert::TaskLogic> inner_;
  const std::optional<Triplet>* subgoal_;
};

}  // namespace

PlannerOracleController::PlannerOracleController(const PlannerOracleOptions& options)
    : options_(options), planning_(options.planning) {
  executor_ = std::make_unique<expert::ExpertController>(
      options_.expert, [this](const std::vector<Triplet>& goal) -> std::unique_ptr<expert::TaskLogic> {
        return std::make_unique<OracleSkillLogic>(goal, &subgoal_);
      });
}

ControllerSpecs PlannerOracleController::specs() const {
  ControllerSpecs s;
  s.name = "tts_planner_oracle";
  s.privileged = true;  // the oracle skills read the true state
  s.needs_segmentation = true;
  s.control_rate_hz = options_.expert.control_rate_hz;
  return s;
}

void PlannerOracleController::Reset(const EpisodeInfo& episode, const GroundTruth* ground_truth) {
  executor_->Reset(episode, ground_truth);
  planning_.Reset(episode.seed);
  subgoal_.reset();
}

Action PlannerOracleController::Step(const Observation& obs, StepReport* report) {
  planning_.Step(obs, report);
  subgoal_ = planning_.subgoal();
  const Action action = executor_->Step(obs, report);
  // The trace's subgoal is the planner's triplet, not the executor's motion phase.
  report->subgoal = subgoal_;
  return action;
}

}  // namespace tts::controllers::oracle
