#include "controllers/tts/loop/planning_stack.h"

#include <cmath>
#include <set>
#include <stdexcept>

#include "common/config/data_path.h"
#include "common/relations/vocabulary.h"
#include "controllers/tts/relation/verifier_model.h"

namespace tts::controllers::loop {
namespace {

namespace rel = relations;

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

PlanningStack::PlanningStack(const PlanningOptions& options) : options_(options) {
  relation::SetNumThreads(options_.torch_threads);
  if (options_.variant != "timer") {
    const std::string mode = options_.relation_mode;
    std::shared_ptr<relation::RelationVerifier> verifier;
    std::shared_ptr<relation::LtpPredictor> ltp;
    if (mode != "only_ltp")
      verifier = relation::LearnedVerifier::Load(config::ResolveDataPath(options_.verifier_checkpoint));
    if (mode != "only_verifier") ltp = relation::LtpPredictor::Load(config::ResolveDataPath(options_.checkpoint));
    if (mode == "only_ltp") monitor_ = relation::MakeLtpMonitor(ltp, options_.flag_window);
    if (mode == "cascade") {
      relation::CascadeOptions cascade;
      cascade.flag_window = options_.cascade_flag_window;
      cascade.reject_backoff_checks = options_.cascade_reject_backoff_checks;
      monitor_ = relation::MakeCascadeMonitor(ltp, verifier, cascade);
    }
    if (mode == "only_verifier") monitor_ = relation::MakeVerifierMonitor(verifier);
  }
  if (options_.variant == "full") {
    graphs_["dsb"] = planner::LoadTemporalGraph(config::ResolveDataPath(options_.graphs.dsb));
    graphs_["ss"] = planner::LoadTemporalGraph(config::ResolveDataPath(options_.graphs.ss));
    graphs_["dpp"] = planner::LoadTemporalGraph(config::ResolveDataPath(options_.graphs.dpp));
  }
}

void PlanningStack::Reset(uint64_t episode_seed) {
  perception_ = std::make_unique<perception::PerceptionStandIn>(options_.perception, episode_seed ^ 0x5eed5eedull);
  if (monitor_) monitor_->Reset();
  planner_.reset();
  subgoal_.reset();
  instances_.clear();
  relations_.clear();
  started_ = false;
  failed_ = false;
  steps_ = 0;
  timer_plan_.clear();
}

int PlanningStack::RelationCode(const std::string& subject, const std::string& object) const {
  const auto it = relations_.find({subject, object});
  return it == relations_.end() ? -1 : it->second;
}

void PlanningStack::Start(const Observation& obs, StepReport* report) {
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
    po.placed_after_release = options_.placed_after_release;
    po.guard_confirm_checks = options_.guard_confirm_checks;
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

void PlanningStack::Check(const Observation& obs, StepReport* report) {
  const relation::RelationCheck check = monitor_->Check(obs.views, instances_, obs.robot.gripper_width_m);
  report->compute_time_s += check.modelled_compute_s;
  for (const std::string& e : check.events) report->events.push_back(e);
  planner::RelationTable table;
  relations_.clear();
  for (const relation::PairRelation& p : check.table) {
    if (p.code < 0) continue;
    table.Set(p.subject, p.object, rel::Name(p.code));
    relations_[{p.subject, p.object}] = p.code;
  }
  const bool hand_open = obs.robot.gripper_width_m > options_.open_hand_m;
  for (std::string& e : planner_->Update(table, obs.t_s, hand_open)) report->events.push_back("planner: " + std::move(e));
  subgoal_ = planner_->subgoal();
}

void PlanningStack::TimerStep(const Observation& obs, StepReport* report) {
  const long k = static_cast<long>(std::floor((obs.t_s - timer_start_s_) / options_.timer_s));
  std::optional<Triplet> next;
  if (k >= 0 && k < static_cast<long>(timer_plan_.size())) next = timer_plan_[k];
  if (next != subgoal_) {
    report->events.push_back("planner: subgoal -> " + (next ? next->ToString() : std::string("(none)")) +
                             " (timer, no relation checks)");
    subgoal_ = next;
  }
}

void PlanningStack::Step(const Observation& obs, StepReport* report) {
  perception::LabelMap labels(obs.segmentation_labels.begin(), obs.segmentation_labels.end());
  instances_.clear();
  for (const robots::CameraFrame& view : obs.views) instances_.push_back(perception_->Perceive(view, labels));
  if (!started_) Start(obs, report);
  if (!failed_) {
    if (options_.variant == "timer")
      TimerStep(obs, report);
    else if (steps_ % options_.check_every_steps == 0)
      Check(obs, report);
  }
  ++steps_;
}

}  // namespace tts::controllers::loop
