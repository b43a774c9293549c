#include "controllers/tts/oracle/planner_oracle_controller.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include "common/config/data_path.h"
#include "common/relations/vocabulary.h"
#include "controllers/expert/scene_geometry.h"
#include "controllers/ground_truth.h"
#include "controllers/tts/relation/verifier_model.h"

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

std::string FamilyOf(planner::TaskForm form) {
  switch (form) {
    case planner::TaskForm::kBalance:
      return "dsb";
    case planner::TaskForm::kStack:
      return "ss";
    case planner::TaskForm::kPlace:
      return "dpp";
  }
  return "";
}

}  // namespace

PlannerOracleController::PlannerOracleController(const PlannerOracleOptions& options) : options_(options) {
  relation::SetNumThreads(options_.torch_threads);
  if (options_.variant != "timer") {
    const std::string mode = options_.relation_mode;
    std::shared_ptr<relation::RelationVerifier> verifier;
    if (mode != "only_ltp")
      verifier = relation::LearnedVerifier::Load(config::ResolveDataPath(options_.verifier_checkpoint));
    if (mode != "only_verifier") ltp_ = relation::LtpPredictor::Load(config::ResolveDataPath(options_.checkpoint));
    if (mode == "only_ltp") monitor_ = relation::MakeLtpMonitor(ltp_, options_.flag_window);
    if (mode == "cascade") {
      relation::CascadeOptions cascade;
      cascade.flag_window = options_.cascade_flag_window;
      cascade.reject_backoff_checks = options_.cascade_reject_backoff_checks;
      monitor_ = relation::MakeCascadeMonitor(ltp_, verifier, cascade);
    }
    if (mode == "only_verifier") monitor_ = relation::MakeVerifierMonitor(verifier);
  }
  if (options_.variant == "full") {
    graphs_["dsb"] = planner::LoadTemporalGraph(config::ResolveDataPath(options_.graphs.dsb));
    graphs_["ss"] = planner::LoadTemporalGraph(config::ResolveDataPath(options_.graphs.ss));
    graphs_["dpp"] = planner::LoadTemporalGraph(config::ResolveDataPath(options_.graphs.dpp));
  }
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
  s.check_every_steps = options_.check_every_steps;
  return s;
}

void PlannerOracleController::Reset(const EpisodeInfo& episode, const GroundTruth* ground_truth) {
  executor_->Reset(episode, ground_truth);
  seed_ = episode.seed;
  perception_ = std::make_unique<perception::PerceptionStandIn>(options_.perception, seed_ ^ 0x5eed5eedull);
  if (monitor_) monitor_->Reset();
  planner_.reset();
  subgoal_.reset();
  started_ = false;
  failed_ = false;
  steps_ = 0;
  timer_plan_.clear();
}

void PlannerOracleController::Start(const Observation& obs, StepReport* report) {
  started_ = true;
  std::set<std::string> unique;
  for (const auto& [id, noun] : obs.segmentation_labels) unique.insert(noun);
  const std::vector<std::string> nouns(unique.begin(), unique.end());
  try {
    const planner::ParsedInstruction parsed = planner::ParseInstruction(obs.instruction, nouns);
    planner::PlannerOptions po;
    po.use_graph = options_.variant == "full";
    po.lookahead = options_.lookahead;
    po.settle_s = options_.settle_s;
    const std::string family = FamilyOf(parsed.form);
    const planner::TemporalGraph* graph = po.use_graph ? &graphs_.at(family) : nullptr;
    planner_ = std::make_unique<planner::TaskPlanner>(po, planner::MakeEmbeddedGenerator(), graph);
    planner_->Reset(obs.instruction, nouns);
    std::string goal;
    for (const Triplet& g : parsed.goal) goal += (goal.empty() ? "" : ", ") + g.ToString();
    report->events.push_back("planner (" + options_.variant + ", " + family + " graph" + (graph ? "" : " not used") +
                             "): goal " + goal);
    if (options_.variant == "timer") {
      if (parsed.form == planner::TaskForm::kBalance) {
        for (const std::string& n : nouns)
          if (n != rel::kGripper && n != rel::kLeftPan && n != rel::kRightPan)
            timer_plan_.push_back({n, rel::kIn, rel::kRightPan});
      } else {
        timer_plan_ = parsed.goal;
      }
      timer_start_s_ = obs.t_s;
    }
  } catch (const std::invalid_argument& e) {
    failed_ = true;
    report->declare_failure = true;
    report->failure_reason = std::string("planner: ") + e.what();
  }
}

void PlannerOracleController::Check(const Observation& obs, StepReport* report) {
  std::vector<std::vector<perception::InstanceView>> instances;
  perception::LabelMap labels(obs.segmentation_labels.begin(), obs.segmentation_labels.end());
  for (const robots::CameraFrame& view : obs.views) instances.push_back(perception_->Perceive(view, labels));
  const relation::RelationCheck check = monitor_->Check(obs.views, instances, obs.robot.gripper_width_m);
  report->compute_time_s += check.modelled_compute_s;
  for (const std::string& e : check.events) report->events.push_back(e);
  planner::RelationTable table;
  for (const relation::PairRelation& p : check.table)
    if (p.code >= 0) table.Set(p.subject, p.object, rel::Name(p.code));
  for (std::string& e : planner_->Update(table, obs.t_s)) report->events.push_back("planner: " + std::move(e));
  subgoal_ = planner_->subgoal();
}

void PlannerOracleController::TimerStep(const Observation& obs, StepReport* report) {
  const long k = static_cast<long>(std::floor((obs.t_s - timer_start_s_) / options_.timer_s));
  std::optional<Triplet> next;
  if (k >= 0 && k < static_cast<long>(timer_plan_.size())) next = timer_plan_[k];
  if (next != subgoal_) {
    report->events.push_back("planner: subgoal -> " + (next ? next->ToString() : std::string("(none)")) +
                             " (timer, no relation checks)");
    subgoal_ = next;
  }
}

Action PlannerOracleController::Step(const Observation& obs, StepReport* report) {
  if (!started_) Start(obs, report);
  if (!failed_) {
    if (options_.variant == "timer")
      TimerStep(obs, report);
    else if (steps_ % options_.check_every_steps == 0)
      Check(obs, report);
  }
  ++steps_;
  const Action action = executor_->Step(obs, report);
  // The trace's subgoal is the planner's triplet, not the executor's motion phase.
  report->subgoal = subgoal_;
  return action;
}

}  // namespace tts::controllers::oracle
