#pragma once
// `tts`: the whole Triplet-to-Track system in the loop (issue 13; ARCHITECTURE §1). At 15 Hz:
// the planning side (loop/planning_stack.h: perception stand-in, relation monitor every
// check_every_steps steps, graph-guarded planner with guards and replanning) sets the active
// subgoal; the Track Predictor gives both views' track prior for it (points seeded in the
// masks of its x and y); the Action Policy turns observation, subgoal and prior into an action
// chunk; overlapping chunks are ensembled into the step's action (or, for a policy with
// `output: waypoint`, a waypoint the arm moves towards: policy/waypoint_follower.h). Sees only the Observation:
// camera frames (with the stand-in's instance masks and nouns), proprioception, instruction.
// When the plan has no next subgoal (done, or waiting for the scale to settle) the policy goes on
// with the last one: in the demos the release and the retreat follow a subgoal's change. Before
// the first subgoal it holds still. A waypoint policy that leaves the arm where it is for
// stall_s (nothing in the demos shows what to do after, say, a block dropped beside its target)
// sends it back to its start pose, where the demos begin, and goes on from there.

#include <deque>
#include <memory>
#include <optional>
#include <vector>

#include "controllers/controller.h"
#include "controllers/tts/loop/planning_stack.h"
#include "controllers/tts/policy/approach.h"
#include "controllers/tts/policy/look_timer.h"
#include "controllers/tts/policy/phase_mask.h"
#include "controllers/tts/policy/policy_input.h"
#include "controllers/tts/policy/policy_model.h"
#include "controllers/tts/policy/waypoint_follower.h"
#include "controllers/tts/policy/waypoint_latch.h"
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
  // A waypoint policy's action: the (averaged) waypoint, followed; or, after a stall, the way
  // back to the start pose.
  Action FollowWaypoint(const policy::PolicyAction& waypoint, const robots::RobotState& robot, StepReport* report);
  // The hand's phase now (policy/phase_mask.h), from the follower's gripper state and the robot.
  policy::HandPhase Hand(const robots::RobotState& robot) const;
  policy::PhaseMaskOptions PhaseOptions() const;
  // approach_within_m: a waypoint against x (hand open) or y (holding) approached from above
  // (policy/approach.h), the gripper as it is until the descent.
  void Approach(const robots::RobotState& robot, policy::PolicyAction* next) const;
  // look_again_s: the subgoal's y, or x while not held, perceived in neither view this long:
  // to the start pose, and held there while it stays unseen (last_ is then this step's action).
  bool LookAgain(const robots::RobotState& robot, StepReport* report);
  // y_remember_near_m: while holding, y's perceived top as last perceived with the TCP farther
  // than this (xy) from it, used in anchors_ when nearer (x and the hand hide y then).
  void RememberY(const robots::RobotState& robot);
  // release_open_above_m: a release asked for over y, with the TCP at or below its waypoint,
  // happens where the TCP is.
  void ReleaseBelow(const robots::RobotState& robot, policy::PolicyAction* next) const;
  // release_clear_m: a waypoint against y while holding x moved along y's long centre line away
  // from what is perceived in y (policy/release_spot.h); x and y as the policy input `in`
  // estimated them.
  void SpreadRelease(const Observation& obs, const policy::SubgoalSpec& spec, const policy::PolicyInput& in,
                     policy::PolicyAction* next) const;
  // The next waypoint on the way to `pose` (the start pose, a look pose): with
  // approach_within_m, straight up to its height first.
  policy::PolicyAction PoseStep(const robots::RobotState& robot, const Eigen::Isometry3d& pose) const;

  TtsOptions options_;
  loop::PlanningStack planning_;
  std::unique_ptr<track::TrackPredictor> tracker_;
  std::unique_ptr<policy::ActionPolicy> policy_;
  // The chunks predicted for this step and the next ones, oldest first; chunks_[i][j] is the
  // prediction for step (now - age_i + j).
  std::deque<std::vector<policy::PolicyAction>> chunks_;
  bool waypoints_ = false;  // the policy's output is a waypoint
  policy::WaypointFollower follower_;
  bool follower_started_ = false;  // Reset from the first observation's robot state
  // phase_mask: the follower's gripper state as last seen, and the TCP (xy) when it last changed.
  bool grip_closed_ = false;
  std::optional<Eigen::Vector2d> grip_changed_xy_;
  int tcp_reached_at_change_ = 0;  // tcp_latch_.reached() then
  std::optional<policy::PolicyAction> waypoint_;  // the averaged waypoint of this subgoal
  // Stall recovery (options stall_s, stall_radius_m): the TCP has stayed near stall_anchor_
  // since step stall_since_; recovering_: on the way back to home_, the first TCP pose.
  Eigen::Isometry3d home_ = Eigen::Isometry3d::Identity();
  Eigen::Vector3d stall_anchor_ = Eigen::Vector3d::Zero();
  long steps_ = 0, stall_since_ = 0, last_follow_ = -2;
  bool recovering_ = false;
  int anchor_ = -1;  // output: anchored: the class of the last waypoint (an event when it changes)
  policy::WaypointLatch tcp_latch_;  // waypoints against the TCP (latch_tcp_waypoints)
  std::optional<Triplet> pursued_;  // what the policy is conditioned on: the planner's, or its last one
  int relation_from_ = 0;
  std::optional<Action> last_;
  bool unseen_ = false;  // the subgoal's x or y perceived in neither view (reported on change)
  // look_again_s: y unseen, or x unseen and not held (policy/look_timer.h).
  policy::LookTimer look_timer_;
  int look_pose_ = 0;      // look_scan_m: which look pose (start, left, right)
  long look_since_ = -1;   // the step it was reached, -1 before
  policy::Anchors anchors_;  // output: anchored: where the anchors were perceived this step
  std::optional<Eigen::Vector3d> y_remembered_;  // y_remember_near_m
};

}  // namespace tts::controllers::tts_loop
