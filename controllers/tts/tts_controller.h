#pragma once
// `tts`: the whole Triplet-to-Track system in the loop (issue 13; ARCHITECTURE §1). At 15 Hz:
// the planning side (loop/planning_stack.h: perception stand-in, relation monitor every
// check_every_steps steps, graph-guarded planner with guards and replanning) sets the active
// subgoal; the Track Predictor gives both views' track prior for it (points seeded in the
// masks of its x and y); the Action Policy turns observation, subgoal and prior into an action
// chunk; overlapping chunks are ensembled into the step's action. Sees only the Observation:
// camera frames (with the stand-in's instance masks and nouns), proprioception, instruction.
// When the plan has no next subgoal (done, or waiting for the scale to settle) the policy goes on
// with the last one: in the demos the release and the retreat follow a subgoal's change. Before
// the first subgoal it holds still.

#include <deque>
#include <memory>
#include <optional>
#include <vector>

#include "controllers/controller.h"
#include "controllers/tts/loop/planning_stack.h"
#include "controllers/tts/policy/policy_input.h"
#include "controllers/tts/policy/policy_model.h"
#include "controllers/tts/track/track_model.h"
#include "controllers/tts/tts_options.h"

namespace tts::controllers::tts_loop {

class TtsController final : public Controller {
 public:
  // Loads every checkpoint and graph the options name (paths relative to the data root). Throws
  // std::runtime_error naming a file that cannot be loaded or a track predictor that does not
  // fit the policy.
  explicit TtsController(const TtsOptions& options);

  ControllerSpecs specs() const override;
  void Reset(const EpisodeInfo& episode, const GroundTruth* ground_truth) override;
  Action Step(const Observation& observation, StepReport* report) override;

 private:
  // The policy's chunk for this step (decoded to absolute targets); the track prior goes into
  // report->tracks for videos.
  std::vector<policy::PolicyAction> PredictChunk(const Observation& obs, const Triplet& subgoal, StepReport* report);
  Action Ensemble() const;

  TtsOptions options_;
  loop::PlanningStack planning_;
  std::unique_ptr<track::TrackPredictor> tracker_;
  std::unique_ptr<policy::ActionPolicy> policy_;
  // The chunks predicted for this step and the next ones, oldest first; chunks_[i][j] is the
  // prediction for step (now - age_i + j).
  std::deque<std::vector<policy::PolicyAction>> chunks_;
  std::optional<Triplet> pursued_;  // what the policy is conditioned on: the planner's, or its last one
  int relation_from_ = 0;
  std::optional<Action> last_;
  bool unseen_ = false;  // the subgoal's x or y perceived in neither view (reported on change)
};

}  // namespace tts::controllers::tts_loop
