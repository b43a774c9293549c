#pragma once
// The scripted, privileged expert: reads the true state through GroundTruth and solves every
// task family with pick and place primitives. Transit between hover poses is planned in joint
// space with OMPL (ompl_planner.h) against GroundTruth::ArmCollisionFree; approach, descent,
// lift and release are straight Cartesian segments through IK; all of it is time
// parameterised within the Panda's velocity and acceleration limits and streamed as one TCP
// target per control step (primitive_executor.h). What to move next comes from the task
// logic of the goal's shape (task_logic.h), re-decided from the true state whenever the arm
// is free, so perturbations are handled by deciding again; an object lost from the gripper is
// noticed at once ("replan") and picked again. Subgoals are reported as triplets:
// (gripper, over, x) -> (gripper, grasped, x) -> (x, over, B) -> (x, in|on, B) ->
// (gripper, not_grasped, x).
//
// With ExpertOptions::human_style the same planner demonstrates like a person (for the human
// hand, harness/rig/embodiment.h): from the episode seed it draws a speed scale on every
// speed and velocity limit and a hover height (human_style.h), comes down onto grasps and
// placements from a hover point off to one side (a slanted approach, kept only where the
// ghost arm's collision check clears it), may pause at phase boundaries, and lets its
// transits wander slightly (fading to nothing at their ends, so grasps and placements stay
// exact; dropped if the wavy path would not clear). Without it the expert is unchanged.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "controllers/controller.h"
#include "controllers/expert/arm_model.h"
#include "controllers/expert/expert_options.h"
#include "controllers/expert/human_style.h"
#include "controllers/expert/ompl_planner.h"
#include "controllers/expert/primitive_executor.h"
#include "controllers/expert/scene_geometry.h"
#include "controllers/expert/task_logic.h"
#include "controllers/expert/trajectory.h"

namespace tts::controllers::expert {

// Where the expert's decisions (what to move next, and where) come from: by default the task
// logic of the goal's shape (MakeTaskLogic); the oracle skill executor (controllers/tts/oracle)
// passes one that carries out a planner's triplets instead.
using TaskLogicFactory = std::function<std::unique_ptr<TaskLogic>(const std::vector<Triplet>& goal)>;

class ExpertController final : public Controller {
 public:
  explicit ExpertController(ExpertOptions options = {}, TaskLogicFactory make_logic = {});

  ControllerSpecs specs() const override;
  void Reset(const EpisodeInfo& episode, const GroundTruth* ground_truth) override;
  Action Step(const Observation& observation, StepReport* report) override;

 private:
  enum class Phase { kIdle, kToPick, kDescend, kGrasp, kLift, kToPlace, kLower, kRelease, kRetreat };

  // One phase's step: what the phase ends with, and the motion of the next.
  void Advance(const Observation& obs, StepReport* report);
  void StartPick(const Observation& obs, StepReport* report);      // kIdle: decide, then over the object
  void DescendToPick(const Observation& obs, StepReport* report);  // kToPick: down to the grasp
  void LiftOrLetGo(const Observation& obs, StepReport* report);    // kGrasp: lift, or a missed grasp
  void CarryToPlace(const Observation& obs, StepReport* report);   // kLift: over the release pose
  void RetreatFromPlace(const Observation& obs);                   // kRelease: up and away
  // The TCP's turn about z (rad) from `yaw` for placing `held` as `place` asks.
  double PlacementTurn(const PlaceTarget& place, const ObjectTruth& held, double yaw) const;
  // The hover above a release pose.
  Eigen::Isometry3d PlaceHover(const Observation& obs, const Eigen::Isometry3d& release_pose);
  bool HeldInHand(const Observation& obs) const;
  void Replan(const std::string& why, StepReport* report);
  void Fail(const std::string& why, StepReport* report);

  // Motions (world-frame targets), pushed onto the executor; false if no motion was found.
  bool Transit(const Observation& obs, const Eigen::Isometry3d& world_T_tcp, const std::vector<std::string>& ignore,
               std::string* why);
  bool Linear(const Observation& obs, const Eigen::Isometry3d& world_T_tcp, double speed_mps);
  // A straight TCP segment (base frame) from configuration q_from, timed at speed_mps: appends
  // the per-step targets and gives the end configuration.
  bool LinearPath(const Eigen::Isometry3d& from, const Eigen::Isometry3d& to, const Vector7d& q_from, double speed_mps,
                  std::vector<Eigen::Isometry3d>* targets, Vector7d* q_to);
  // World yaw of the line from the robot base to a point (where the wrist rests facing it).
  double Bearing(const Eigen::Vector3d& world_point) const;
  // Human style: a hover point off to the side of `hover` (above `end`), if the straight
  // descent from it clears; else `hover`.
  Eigen::Isometry3d SlantedHover(const Observation& obs, const Eigen::Isometry3d& end_world,
                                 const Eigen::Isometry3d& hover_world);
  // Whether the arm clears everything along a straight TCP line (world poses), except its last
  // `short_m` (where the fingers meet the object or the object its support).
  bool SegmentFree(const Observation& obs, const Eigen::Isometry3d& from_world, const Eigen::Isometry3d& to_world,
                   double short_m);
  // Human style: the transit's targets (base frame) made slightly wavy, if reachable and clear.
  void AddPathNoise(const Vector7d& q_start, std::vector<Eigen::Isometry3d>* targets);
  Eigen::Isometry3d WorldTcp(const Observation& obs) const { return world_T_base_ * obs.robot.base_T_tcp; }
  Eigen::Isometry3d CommandedWorldTcp() const { return world_T_base_ * executor_.arm_target(); }

  TaskLogicFactory make_logic_;  // empty: MakeTaskLogic
  ExpertOptions base_options_;   // as configured
  ExpertOptions options_;        // this episode's: the configured ones, scaled by the human style
  std::optional<HumanStyle> style_;
  bool pause_pending_ = false;             // a phase's motion ran since the last pause draw
  std::vector<std::string> style_events_;  // for the trace, reported at the next step
  ArmModel arm_;
  PrimitiveExecutor executor_;
  const GroundTruth* truth_ = nullptr;
  std::unique_ptr<TaskLogic> logic_;
  std::uint64_t seed_ = 0;
  std::uint64_t queries_ = 0;  // plan and IK queries so far (their seeds)
  Eigen::Isometry3d world_T_base_ = Eigen::Isometry3d::Identity();

  bool started_ = false;
  Phase phase_ = Phase::kIdle;
  MoveDecision decision_;
  Grasp grasp_;
  std::string held_;
  std::optional<Triplet> subgoal_;
  Triplet placed_;  // subgoal of the lowering
  double release_opening_ = 0.08;
  int failures_ = 0;
  double retry_at_s_ = 0.0;
  double t_s_ = 0.0;
};

}  // namespace tts::controllers::expert
