#include "harness/episode/episode_runner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <sstream>

#include "common/config/text_hash.h"
#include "harness/episode/action_applier.h"
#include "harness/episode/event_queue.h"
#include "harness/episode/grasp_probe.h"
#include "harness/episode/provenance.h"
#include "harness/episode/resolved_config.h"
#include "harness/episode/segmentation_labels.h"
#include "harness/episode/sim_ground_truth.h"
#include "harness/episode/trace_writer.h"
#include "harness/rig/sim_rig.h"
#include "harness/world/scene_config.h"
#include "robots/safety/safe_backend.h"
#include "scenarios/task.h"

namespace tts::episode {
namespace {

using nlohmann::ordered_json;
using relations::Triplet;

ordered_json TripletsJson(const std::vector<Triplet>& triplets) {
  ordered_json out = ordered_json::array();
  for (const Triplet& t : triplets) out.push_back({t.subject, t.relation, t.object});
  return out;
}

// A position (m) as whole millimetres, [x, y, z].
ordered_json Millimetres(const Eigen::Vector3d& m) {
  const Eigen::Vector3d mm = 1000 * m;
  return {std::lround(mm.x()), std::lround(mm.y()), std::lround(mm.z())};
}

// One episode's mutable state, driven by the event queue.
class Episode {
 public:
  Episode(const scenarios::ScenarioSpec& spec, uint64_t seed, controllers::Controller* controller,
          const RunOptions& options)
      : spec_(spec),
        seed_(seed),
        controller_(controller),
        options_(options),
        specs_(controller->specs()),
        task_(spec, seed),
        trace_(options.trace_path) {}

  metrics::ResultRecord Run();

 private:
  void Setup();
  void ControlStep();
  void ApplyPending();
  void PerturbationStep();
  void ProgressCheck();
  void Finish(const std::string& outcome, const std::string& reason, const std::string& error = "");
  // Writes which robot links began or ended touching which objects since the last check
  // (sampled at the progress checks, once a control period), each with where the link frame
  // and the object were then (world frame, mm).
  void TraceContacts(const world::World& world);
  // Writes the safety layer's clips, refusals and stops since the last call to the trace.
  void TraceSafetyEvents();
  double t() const { return rig_->world().time_s(); }
  // What the controller perceives objects with, for the trace.
  std::string PerceptionName() const {
    return specs_.needs_segmentation
               ? "stand-in: rendered instance masks + label map (segmentation id -> instance name)"
               : "none";
  }
  int CameraWidth() const { return EpisodeCameraSize(spec_, specs_, options_).width; }
  int CameraHeight() const { return EpisodeCameraSize(spec_, specs_, options_).height; }
  int64_t Steps(double seconds) const {
    return std::max<int64_t>(1, std::llround(seconds / rig_->world().config().physics.time_step_s));
  }

  const scenarios::ScenarioSpec& spec_;
  uint64_t seed_;
  controllers::Controller* controller_;
  RunOptions options_;
  controllers::ControllerSpecs specs_;
  scenarios::Task task_;
  TraceWriter trace_;
  std::unique_ptr<rig::SimRig> rig_;
  std::unique_ptr<SimGroundTruth> ground_truth_;
  std::unique_ptr<robots::SafeBackend> safety_;
  bool awaiting_action_ = false;  // held during modelled compute time
  std::unique_ptr<ActionApplier> applier_;
  EventQueue queue_;
  int64_t step_ = 0;
  int64_t control_period_ = 16;

  std::map<uint16_t, std::string> segmentation_labels_;  // the perception stand-in's, if asked for
  controllers::Action pending_action_;
  std::string current_subgoal_;
  std::vector<std::string> step_perturbations_;
  std::vector<Triplet> relations_;
  std::vector<std::pair<int, int>> contacts_;  // (robot link, object) touching at the last check
  double goal_since_s_ = -1.0;
  bool done_ = false;
  metrics::ResultRecord record_;
};

void Episode::Setup() {
  rig_ = std::make_unique<rig::SimRig>(task_.scene(), CameraWidth(), CameraHeight(), options_.embodiment);
  task_.Build(&rig_->world());
  rig_->cameras().SetSegmentation(specs_.needs_segmentation || options_.force_segmentation);
  // The sensor noise's own stream of the episode seed, apart from the task's draws.
  rig_->cameras().SeedNoise(seed_ ^ 0x9e3779b97f4a7c15ull);
  control_period_ = Steps(1.0 / specs_.control_rate_hz);
  robots::RobotBackend* backend = &rig_->backend();
  if (options_.embodiment == rig::Embodiment::kRobot) {
    const robots::SafetyLimits limits = options_.safety_limits_path.empty()
                                            ? robots::PandaSafetyLimits()
                                            : robots::LoadSafetyLimits(options_.safety_limits_path);
    safety_ = std::make_unique<robots::SafeBackend>(&rig_->backend(), rig_->backend().ik(), limits,
                                                    1.0 / specs_.control_rate_hz);
    backend = safety_.get();
  }
  applier_ = std::make_unique<ActionApplier>(backend);
  if (specs_.privileged) ground_truth_ = std::make_unique<SimGroundTruth>(&rig_->world(), &task_);

  if (specs_.needs_segmentation) segmentation_labels_ = SegmentationLabels(rig_->world(), task_);

  controllers::EpisodeInfo info;
  info.scenario = spec_.name;
  info.instruction = task_.instruction();
  info.seed = seed_;
  info.time_limit_s = task_.time_limit_s();
  controller_->Reset(info, ground_truth_.get());

  relations_ = task_.TrueRelations(rig_->world().SceneSnapshot());
  ordered_json start;
  start["scenario"] = spec_.name;
  start["seed"] = seed_;
  start["controller"] = specs_.name;
  start["embodiment"] = rig::ToString(options_.embodiment);
  start["privileged"] = specs_.privileged;
  start["instruction"] = task_.instruction();
  // Which perception the controller had (only written when it asked for the stand-in, so
  // traces of controllers without it are as before).
  if (specs_.needs_segmentation) start["perception"] = PerceptionName();
  start["goal"] = TripletsJson(task_.goal());
  start["relations"] = TripletsJson(relations_);
  ordered_json objects = ordered_json::array();
  const world::World& world = rig_->world();
  for (int o = 0; o < world.num_objects(); ++o) {
    const Eigen::Vector3d p = world.ObjectPose(o).translation();
    objects.push_back({{"name", world.object_spec(o).name}, {"position", {p.x(), p.y(), p.z()}}});
  }
  start["objects"] = objects;
  trace_.Write(0.0, "episode_start", start);

  queue_.Schedule(0, EventKind::kControlStep);
  queue_.Schedule(0, EventKind::kPerturbation);
  queue_.Schedule(0, EventKind::kProgressCheck);
}

void Episode::ControlStep() {
  controllers::Observation obs;
  obs.t_s = t();
  obs.views = rig_->cameras().Capture();
  obs.robot = rig_->backend().ReadState();
  obs.instruction = task_.instruction();
  if (specs_.needs_segmentation) obs.segmentation_labels = segmentation_labels_;
  controllers::StepReport report;
  pending_action_ = controller_->Step(obs, &report);
  if (report.subgoal && report.subgoal->ToString() != current_subgoal_) {
    current_subgoal_ = report.subgoal->ToString();
    trace_.Write(t(), "subgoal",
                 {{"triplet", {report.subgoal->subject, report.subgoal->relation, report.subgoal->object}}});
  }
  for (const std::string& e : report.events) trace_.Write(t(), "controller_event", {{"event", e}});
  if (options_.on_step)
    options_.on_step(
        {obs, pending_action_, {t(), current_subgoal_, step_perturbations_, report.events, report.tracks}, rig_->world(),
         task_});
  step_perturbations_.clear();
  if (report.declare_failure) {
    Finish(metrics::kOutcomeDeclaredFailure, "the controller gave up: " + report.failure_reason);
    return;
  }
  if (report.compute_time_s > 0) {
    // The decision takes modelled compute time: the robot holds still, the clock runs on,
    // and the action comes when the computation would have finished.
    applier_->Hold();
    awaiting_action_ = true;
    TraceSafetyEvents();
    trace_.Write(t(), "compute", {{"seconds", report.compute_time_s}});
    const int64_t latency = Steps(report.compute_time_s);
    queue_.Schedule(step_ + latency, EventKind::kApplyAction);
    queue_.Schedule(step_ + latency + control_period_, EventKind::kControlStep);
    return;
  }
  ApplyPending();
  queue_.Schedule(step_ + control_period_, EventKind::kControlStep);
}

void Episode::ApplyPending() {
  awaiting_action_ = false;
  const ApplyResult r = applier_->Apply(pending_action_);
  TraceSafetyEvents();
  if (!r.ik_ok) trace_.Write(t(), "ik_failure", {{"note", "TCP target unreachable; the arm kept its previous target"}});
  if (r.grasp_started && trace_.enabled())
    trace_.Write(t(), "grasp_start", GraspStartFields(rig_->world(), pending_action_.gripper_width_m));
}

void Episode::TraceSafetyEvents() {
  if (!safety_) return;
  for (const robots::SafetyEvent& e : safety_->TakeEvents())
    trace_.Write(t(), "safety", {{"kind", e.kind}, {"detail", e.detail}});
}

void Episode::PerturbationStep() {
  for (const scenarios::PerturbationEvent& e : task_.Perturb(&rig_->world(), t())) {
    trace_.Write(t(), "perturbation",
                 {{"name", e.name},
                  {"trigger", e.trigger},
                  {"effect", e.effect},
                  {"what", e.description},
                  {"added", e.added},
                  {"removed", e.removed},
                  {"moved", e.moved},
                  {"complete", e.complete}});
    step_perturbations_.push_back(e.description);
  }
  queue_.Schedule(step_ + control_period_, EventKind::kPerturbation);
}

void Episode::ProgressCheck() {
  if (safety_) {
    // The harness holds the arm on purpose while a decision takes modelled compute time.
    if (!awaiting_action_) safety_->Watchdog();
    safety_->CheckState();
    TraceSafetyEvents();
  }
  world::World& world = rig_->world();
  const std::string problem = world.HealthProblem();
  if (!problem.empty()) {
    Finish(metrics::kOutcomeError, "error: physics: " + problem, "physics: " + problem);
    return;
  }
  const scenarios::SceneState scene = world.SceneSnapshot();
  const std::vector<Triplet> now = task_.TrueRelations(scene);
  if (now != relations_) {
    ordered_json changes = ordered_json::array();
    for (size_t i = 0; i < now.size() && i < relations_.size(); ++i)
      if (now[i] != relations_[i]) changes.push_back({{"from", relations_[i].ToString()}, {"to", now[i].ToString()}});
    trace_.Write(t(), "relations", {{"changes", changes}});
    relations_ = now;
  }
  if (trace_.enabled()) TraceContacts(world);
  if (task_.GoalHolds(scene)) {
    if (goal_since_s_ < 0) goal_since_s_ = t();
    if (t() - goal_since_s_ >= spec_.success_hold_s - 1e-9) {
      Finish(metrics::kOutcomeSuccess, "");
      return;
    }
  } else {
    goal_since_s_ = -1.0;
  }
  if (t() >= task_.time_limit_s()) {
    std::string missing;
    const std::vector<Triplet> goal = task_.goal();
    for (const Triplet& g : goal)
      if (!scenarios::Holds(scene, task_.relation_scene(), g)) missing += (missing.empty() ? "" : ", ") + g.ToString();
    // Every goal relation holds now but not yet for success_hold_s, or some do not hold.
    std::ostringstream hold;
    hold << "for " << spec_.success_hold_s << " s";
    Finish(metrics::kOutcomeTimeLimit, "time limit: not holding " + (missing.empty() ? hold.str() : missing));
    return;
  }
  queue_.Schedule(step_ + control_period_, EventKind::kProgressCheck);
}

void Episode::TraceContacts(const world::World& world) {
  const std::vector<std::pair<int, int>> now = world.RobotObjectContacts();
  if (now == contacts_) return;
  const auto pairs = [&](const std::vector<std::pair<int, int>>& a, const std::vector<std::pair<int, int>>& b) {
    ordered_json out = ordered_json::array();
    for (const auto& c : a)
      if (!std::binary_search(b.begin(), b.end(), c))
        out.push_back({{"link", world.robot().description().links[c.first].name},
                       {"object", world.object_spec(c.second).name},
                       {"link_mm", Millimetres(world.robot().LinkPose(c.first).translation())},
                       {"object_mm", Millimetres(world.ObjectPose(c.second).translation())}});
    return out;
  };
  trace_.Write(t(), "contacts", {{"began", pairs(now, contacts_)}, {"ended", pairs(contacts_, now)}});
  contacts_ = now;
}

void Episode::Finish(const std::string& outcome, const std::string& reason, const std::string& error) {
  done_ = true;
  record_.outcome = outcome;
  record_.success = outcome == metrics::kOutcomeSuccess;
  record_.failure_reason = reason;
  record_.error = error;
}

metrics::ResultRecord Episode::Run() {
  const auto wall_start = std::chrono::steady_clock::now();
  record_.scenario = spec_.name;
  record_.family = scenarios::ToString(spec_.family);
  record_.setting = scenarios::ToString(spec_.setting);
  record_.controller = specs_.name;
  record_.privileged = specs_.privileged;
  record_.seed = seed_;
  record_.episode_index = options_.episode_index;
  record_.provenance = CurrentProvenance();
  record_.resolved_config = ResolvedConfig(spec_, specs_, options_);
  record_.config_hash = config::TextHash(record_.resolved_config.dump());
  try {
    Setup();
    while (!done_) {
      while (!done_ && !queue_.empty() && queue_.next().step <= step_) {
        switch (queue_.Pop().kind) {
          case EventKind::kControlStep:
            ControlStep();
            break;
          case EventKind::kApplyAction:
            ApplyPending();
            break;
          case EventKind::kPerturbation:
            PerturbationStep();
            break;
          case EventKind::kProgressCheck:
            ProgressCheck();
            break;
        }
      }
      if (done_) break;
      rig_->world().Step();
      ++step_;
    }
  } catch (const std::exception& e) {
    Finish(metrics::kOutcomeError, std::string("error: ") + e.what(), e.what());
  }
  for (const scenarios::PerturbationOutcome& p : task_.PerturbationOutcomes())
    record_.perturbations.push_back({p.name, scenarios::ToString(p.realized), p.firings, p.expected_firings, p.what});
  const std::vector<Triplet> goal = task_.goal();
  record_.subgoals_total = static_cast<int>(goal.size());
  // Where every object ended (world frame, mm): what a failure's trace needs to be read.
  nlohmann::ordered_json final_mm = nlohmann::ordered_json::object();
  if (rig_) {
    const scenarios::SceneState scene = rig_->world().SceneSnapshot();
    for (const Triplet& g : goal) record_.subgoals_reached += scenarios::Holds(scene, task_.relation_scene(), g);
    record_.sim_time_s = t();
    for (const scenarios::ObjectState& o : scene.objects) final_mm[o.name] = Millimetres(o.world_T_object.translation());
  }
  record_.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  trace_.Write(record_.sim_time_s, "outcome",
               {{"outcome", record_.outcome},
                {"success", record_.success},
                {"reason", record_.failure_reason},
                {"subgoals_reached", record_.subgoals_reached},
                {"subgoals_total", record_.subgoals_total},
                {"objects_mm", final_mm}});
  return record_;
}

}  // namespace

metrics::ResultRecord RunEpisode(const scenarios::ScenarioSpec& scenario, uint64_t seed,
                                 controllers::Controller* controller, const RunOptions& options) {
  Episode episode(scenario, seed, controller, options);
  return episode.Run();
}

}  // namespace tts::episode
