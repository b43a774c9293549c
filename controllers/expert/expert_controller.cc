#include "controllers/expert/expert_controller.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>

#include <ompl/util/RandomNumbers.h>

#include "controllers/ground_truth.h"

namespace tts::controllers::expert {
namespace {

std::string Mm(double m) {
  std::ostringstream s;
  s << std::lround(m * 1000) << " mm";
  return s.str();
}

}  // namespace

double ExpertController::Bearing(const Eigen::Vector3d& world_point) const {
  const Eigen::Vector3d p = world_T_base_.inverse() * world_point;
  const Eigen::Vector3d x = world_T_base_.linear().col(0);
  return std::atan2(p.y(), p.x()) + std::atan2(x.y(), x.x());  // world yaw of the base-to-point line
}

ExpertController::ExpertController(ExpertOptions options, TaskLogicFactory make_logic)
    : make_logic_(std::move(make_logic)),
      base_options_(options),
      options_(options),
      executor_(ExecutorOptions{1.0 / options.control_rate_hz}) {}

ControllerSpecs ExpertController::specs() const {
  ControllerSpecs s;
  s.name = "expert";
  s.privileged = true;
  s.control_rate_hz = options_.control_rate_hz;
  return s;
}

void ExpertController::Reset(const EpisodeInfo& episode, const GroundTruth* ground_truth) {
  if (!ground_truth) throw std::invalid_argument("expert: privileged, it needs the ground truth (got none)");
  truth_ = ground_truth;
  seed_ = episode.seed;
  queries_ = 0;
  // OMPL's generator is process-wide: seeded here from the episode seed, and again before
  // every planning query from (episode seed, query number) in PlanJointPath, so that neither
  // an earlier episode in this process nor another planner user shifts this episode's plans.
  ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed_ & 0x7fffffffu) | 1u);
  world_T_base_ = truth_->world_T_base();
  started_ = false;
  phase_ = Phase::kIdle;
  held_.clear();
  subgoal_.reset();
  failures_ = 0;
  retry_at_s_ = 0.0;
  options_ = base_options_;
  style_.reset();
  pause_pending_ = false;
  style_events_.clear();
  if (base_options_.human_style) {
    style_.emplace(seed_, base_options_.human_style_options);
    const double k = style_->speed_scale();
    options_.descend_speed_mps *= k;
    options_.lower_speed_mps *= k;
    options_.transit_velocity_scale *= k;
    options_.transit_accel_scale *= k;
    options_.transit_tcp_speed_mps *= k;
    options_.linear_velocity_scale *= k;
    options_.hover_m = style_->hover_m();
    std::ostringstream s;
    s << "human style: speed x" << std::round(k * 100) / 100 << ", hover " << Mm(options_.hover_m);
    style_events_ = {s.str()};
  }
  std::mt19937_64 trial_draw(seed_ * 0xD1B54A32D192ED03ull + 0x94D049BB133111EBull);
  const bool trial = static_cast<double>(trial_draw() >> 11) * 0x1.0p-53 < options_.scale_trial_probability;
  logic_ = make_logic_ ? make_logic_(truth_->Goal()) : MakeTaskLogic(truth_->Goal(), trial);
}

Action ExpertController::Step(const Observation& obs, StepReport* report) {
  t_s_ = obs.t_s;
  if (!started_) {
    executor_.Reset(obs.robot.base_T_tcp, obs.robot.gripper_width_m);
    started_ = true;
  }
  // The held object must stay between the pads from the lift until it is released.
  if (!held_.empty() && (phase_ == Phase::kLift || phase_ == Phase::kToPlace || phase_ == Phase::kLower) &&
      !HeldInHand(obs)) {
    Replan(held_ + " is no longer in the gripper", report);
  }
  if (executor_.idle()) {
    // A person may stop for a moment once a motion is done, before deciding the next.
    bool paused = false;
    if (style_ && pause_pending_) {
      pause_pending_ = false;
      if (const double pause = style_->Pause(); pause > 0) {
        executor_.Push(Primitive::Wait("pause", pause));
        style_events_.push_back("pause " + std::to_string(std::lround(pause * 1000)) + " ms");
        paused = true;
      }
    }
    if (!paused) {
      Advance(obs, report);
      if (style_ && !executor_.idle()) pause_pending_ = true;
    }
  }
  for (std::string& e : logic_->TakeEvents()) report->events.push_back(std::move(e));
  for (std::string& e : style_events_) report->events.push_back(std::move(e));
  style_events_.clear();
  if (subgoal_) report->subgoal = subgoal_;
  return executor_.Step(obs.robot);
}

bool ExpertController::HeldInHand(const Observation& obs) const {
  const ObjectTruth o = truth_->Object(held_);
  if (!o.present) return false;
  const double d = (WorldBox(o).centre() - WorldTcp(obs).translation()).norm();
  return d < options_.lost_distance_m && obs.robot.gripper_width_m > options_.min_held_width_m;
}

void ExpertController::Replan(const std::string& why, StepReport* report) {
  report->events.push_back("replan: " + why);
  executor_.Clear();
  // Open (nothing is held any more) and decide again from the state as it is now.
  executor_.Push(Primitive::Gripper("open", options_.open_width_m, options_.grasp_force_n));
  held_.clear();
  phase_ = Phase::kIdle;
}

void ExpertController::Fail(const std::string& why, StepReport* report) {
  report->events.push_back("failure: " + why);
  if (++failures_ >= options_.max_consecutive_failures) {
    report->declare_failure = true;
    report->failure_reason = why;
  }
  executor_.Clear();
  if (!held_.empty()) executor_.Push(Primitive::Gripper("open", options_.open_width_m, options_.grasp_force_n));
  held_.clear();
  phase_ = Phase::kIdle;
  retry_at_s_ = t_s_ + options_.retry_delay_s;
}

void ExpertController::StartPick(const Observation& obs, StepReport* report) {
  if (t_s_ < retry_at_s_) return;
  const std::optional<MoveDecision> d = logic_->Next(*truth_, t_s_);
  for (std::string& e : logic_->TakeEvents()) report->events.push_back(std::move(e));
  if (!d) return;  // nothing to do now: hold
  decision_ = *d;
  report->events.push_back("decide: " + d->why);
  const ObjectTruth object = truth_->Object(d->object);
  const std::optional<Grasp> g =
      TopDownGrasp(object, options_.max_grasp_width_m, Bearing(object.world_T_object.translation()));
  if (!g) return Fail("no top-down grasp fits " + d->object, report);
  grasp_ = *g;
  const double opening = std::min(options_.open_width_m, grasp_.width_m + options_.grasp_opening_margin_m);
  if (obs.robot.gripper_width_m < opening - options_.reopen_below_m ||
      obs.robot.gripper_width_m > opening + options_.reopen_above_m)
    executor_.Push(Primitive::Gripper("open", opening, options_.grasp_force_n));
  Eigen::Isometry3d hover = grasp_.Pose();
  hover.translation().z() += options_.hover_m;
  if (style_) hover = SlantedHover(obs, grasp_.Pose(), hover);
  std::string why;
  if (!Transit(obs, hover, {}, &why)) return Fail("no path over " + d->object + ": " + why, report);
  subgoal_ = Triplet{"gripper", "over", d->object};
  phase_ = Phase::kToPick;
}

void ExpertController::Advance(const Observation& obs, StepReport* report) {
  switch (phase_) {
    case Phase::kIdle:
      StartPick(obs, report);
      return;
    case Phase::kToPick:
      DescendToPick(obs, report);
      return;
    case Phase::kDescend:
      executor_.Push(Primitive::Gripper("grasp", 0.0, options_.grasp_force_n, options_.grasp_hold_s));
      phase_ = Phase::kGrasp;
      return;
    case Phase::kGrasp:
      LiftOrLetGo(obs, report);
      return;
    case Phase::kLift:
      CarryToPlace(obs, report);
      return;
    case Phase::kToPlace:
      if (!Linear(obs, grasp_.Pose(), options_.lower_speed_mps)) return Fail("no straight lowering", report);
      subgoal_ = placed_;
      phase_ = Phase::kLower;
      return;
    case Phase::kLower:
      executor_.Push(Primitive::Gripper("release", std::min(options_.open_width_m, release_opening_),
                                        options_.grasp_force_n, options_.release_hold_s));
      phase_ = Phase::kRelease;
      return;
    case Phase::kRelease:
      RetreatFromPlace(obs);
      return;
    case Phase::kRetreat:
      phase_ = Phase::kIdle;
      StartPick(obs, report);
      return;
  }
}

void ExpertController::DescendToPick(const Observation& obs, StepReport* report) {
  // The object may have moved meanwhile (knocked, perturbed): then decide again.
  const ObjectTruth object = truth_->Object(decision_.object);
  const std::optional<Grasp> g =
      TopDownGrasp(object, options_.max_grasp_width_m, Bearing(object.world_T_object.translation()));
  if (!object.present || !g || (g->tcp_world - grasp_.tcp_world).norm() > options_.moved_tolerance_m) {
    phase_ = Phase::kIdle;
    report->events.push_back("replan: " + decision_.object + " moved");
    return;
  }
  if (!Linear(obs, grasp_.Pose(), options_.descend_speed_mps))
    return Fail("no straight descent to " + decision_.object, report);
  subgoal_ = Triplet{"gripper", "grasped", decision_.object};
  phase_ = Phase::kDescend;
}

void ExpertController::LiftOrLetGo(const Observation& obs, StepReport* report) {
  held_ = decision_.object;
  if (!HeldInHand(obs) || obs.robot.gripper_width_m < options_.missed_grasp_fraction * grasp_.width_m) {
    held_.clear();
    report->events.push_back("replan: grasp of " + decision_.object + " missed (width " +
                             Mm(obs.robot.gripper_width_m) + ")");
    executor_.Push(Primitive::Gripper("open", options_.open_width_m, options_.grasp_force_n));
    Eigen::Isometry3d up = CommandedWorldTcp();
    up.translation().z() += options_.hover_m;
    Linear(obs, up, options_.descend_speed_mps);
    if (++failures_ >= options_.max_consecutive_failures) {
      report->declare_failure = true;
      report->failure_reason = "grasp of " + decision_.object + " keeps missing";
    }
    phase_ = Phase::kRetreat;
    return;
  }
  Eigen::Isometry3d up = CommandedWorldTcp();
  up.translation().z() += options_.hover_m;
  if (!Linear(obs, up, options_.descend_speed_mps)) return Fail("no straight lift", report);
  phase_ = Phase::kLift;
}

double ExpertController::PlacementTurn(const PlaceTarget& place, const ObjectTruth& held, double yaw) const {
  double turn = 0.0;
  if (place.tcp_yaw_rad) {
    turn = *place.tcp_yaw_rad - yaw;
    turn = turn - M_PI * std::round(turn / M_PI);
  } else if (place.heading_rad) {
    const Footprint f = HorizontalFootprint(held);
    const double heading = std::atan2(f.axis.y(), f.axis.x());
    const double sym = place.symmetry_rad;
    turn = *place.heading_rad - heading;
    turn = turn - sym * std::round(turn / sym);  // within ±sym/2
  }
  // The hand is symmetric and so are the placements: of the turns equal modulo pi, the one
  // ending nearest the destination's bearing (nearest the rest posture).
  const double bearing = Bearing(place.point_world);
  turn += M_PI * std::round((bearing - (yaw + turn)) / M_PI);
  return turn;
}

Eigen::Isometry3d ExpertController::PlaceHover(const Observation& obs, const Eigen::Isometry3d& release_pose) {
  Eigen::Isometry3d hover = release_pose;
  hover.translation().z() += std::max(options_.place_hover_min_m, options_.hover_m - options_.place_hover_drop_m);
  if (style_) hover = SlantedHover(obs, release_pose, hover);
  return hover;
}

void ExpertController::CarryToPlace(const Observation& obs, StepReport* report) {
  const std::optional<PlaceTarget> place = logic_->Place(*truth_, decision_);
  if (!place) return Fail("nowhere to put " + held_, report);
  const ObjectTruth held = truth_->Object(held_);
  const Eigen::Isometry3d tcp = WorldTcp(obs);
  const Box3 box = WorldBox(held);
  const double below = tcp.translation().z() - box.min.z();  // TCP above the object's bottom
  const Eigen::Vector2d offset = box.centre().head<2>() - tcp.translation().head<2>();
  const double yaw = TopDownYaw(tcp.linear());
  const double turn = PlacementTurn(*place, held, yaw);
  const Eigen::Vector2d turned = Eigen::Rotation2Dd(turn) * offset;
  Eigen::Vector3d release;
  release << place->point_world.head<2>() - turned, place->point_world.z() + place->clearance_m + below;
  Eigen::Isometry3d release_pose = TopDownPose(release, yaw + turn);
  std::string why;
  if (!Transit(obs, PlaceHover(obs, release_pose), {}, &why)) {
    // Keep the grasp's yaw as the fallback.
    release.head<2>() = place->point_world.head<2>() - offset;
    release_pose = TopDownPose(release, yaw);
    if (!Transit(obs, PlaceHover(obs, release_pose), {}, &why))
      return Fail("no path over " + place->destination + ": " + why, report);
  }
  grasp_.tcp_world = release_pose.translation();  // remembered for the lowering
  grasp_.yaw_rad = TopDownYaw(release_pose.linear());
  grasp_.world_R_tcp = release_pose.linear();
  subgoal_ = place->over;
  placed_ = place->placed;
  release_opening_ =
      place->release_opening_m > 0 ? place->release_opening_m : obs.robot.gripper_width_m + options_.release_margin_m;
  phase_ = Phase::kToPlace;
}

void ExpertController::RetreatFromPlace(const Observation& obs) {
  subgoal_ = Triplet{"gripper", "not_grasped", held_};
  held_.clear();
  Eigen::Isometry3d up = CommandedWorldTcp();
  up.translation().z() += options_.retreat_m;
  Linear(obs, up, options_.descend_speed_mps);
  failures_ = 0;
  phase_ = Phase::kRetreat;
}

bool ExpertController::Transit(const Observation& obs, const Eigen::Isometry3d& world_T_tcp,
                               const std::vector<std::string>& ignore, std::string* why) {
  const Eigen::Isometry3d base_T_world = world_T_base_.inverse();
  auto valid = [&](const Vector7d& q) { return truth_->ArmCollisionFree(q, ignore); };
  // Up, over, down: the arm first rises straight to the higher of the two hover heights,
  // transits at that height and comes straight down at the end. A diagonal joint-space path
  // would be free only by the planner's clearance, and the arm does not follow the path
  // exactly between control steps (each joint's servo runs on its own profile).
  const Eigen::Isometry3d start_world = CommandedWorldTcp();
  Eigen::Isometry3d goal_world = world_T_tcp;
  std::vector<Eigen::Isometry3d> targets;
  Vector7d q = obs.robot.q;
  // The arm's commanded configuration: IK of the present target, from the measured joints.
  if (std::optional<Vector7d> qc = arm_.Solve(executor_.arm_target(), q, seed_ + queries_++)) q = *qc;
  const Vector7d q_commanded = q;
  const double high = std::max(start_world.translation().z(), goal_world.translation().z());
  if (start_world.translation().z() < high - options_.height_tolerance_m) {
    Eigen::Isometry3d up = start_world;
    up.translation().z() = high;
    if (!LinearPath(base_T_world * start_world, base_T_world * up, q,
                    options_.descend_speed_mps * options_.rise_speed_factor, &targets, &q)) {
      *why = "no straight rise";
      return false;
    }
  }
  const Vector7d start = q;
  // Leaving the start's neighbourhood is allowed even if it touches something (a released
  // object just below the fingers).
  auto valid_from_start = [&](const Vector7d& x) {
    return (x - start).cwiseAbs().maxCoeff() < options_.start_free_rad || valid(x);
  };
  std::optional<Vector7d> goal;
  Eigen::Isometry3d over = goal_world;
  over.translation().z() = std::max(high, goal_world.translation().z());
  for (int raise = 0; raise < options_.hover_raise_tries && !goal; ++raise) {
    if (raise > 0) over.translation().z() += options_.hover_raise_step_m;
    for (const Vector7d& seed : {start, Vector7d(robots::PandaReadyPose())}) {
      std::optional<Vector7d> qg = arm_.Solve(base_T_world * over, seed, seed_ + queries_++);
      if (qg && valid(*qg)) {
        goal = qg;
        break;
      }
    }
  }
  if (!goal) {
    *why = "no collision-free IK solution over the target";
    return false;
  }
  const JointPath path = PlanJointPath(start, *goal, arm_.lower(), arm_.upper(), valid_from_start,
                                       seed_ * 1000003ull + queries_++, options_.planner);
  if (!path.ok()) {
    *why = ToString(path.status);
    return false;
  }
  TimingLimits limits;
  limits.max_velocity = arm_.max_velocity() * options_.transit_velocity_scale;
  limits.max_acceleration = ArmModel::MaxAcceleration() * options_.transit_accel_scale;
  limits.max_tcp_speed_mps = options_.transit_tcp_speed_mps;
  limits.max_tcp_accel_mps2 = options_.transit_tcp_accel_mps2;
  const std::vector<Vector7d> dense = Densify(path.waypoints, options_.densify_rad);
  std::vector<Eigen::Vector3d> tcp;
  for (const Vector7d& x : dense) tcp.push_back(arm_.FK(x).translation());
  for (const Vector7d& x : TimeParameterize(dense, limits, 1.0 / options_.control_rate_hz, &tcp))
    targets.push_back(arm_.FK(x));
  q = *goal;
  if (over.translation().z() > goal_world.translation().z() + options_.height_tolerance_m &&
      !LinearPath(base_T_world * over, base_T_world * goal_world, q,
                  options_.descend_speed_mps * options_.rise_speed_factor, &targets, &q)) {
    *why = "no straight descent to the hover pose";
    return false;
  }
  if (style_) AddPathNoise(q_commanded, &targets);
  executor_.Push(Primitive::Move("transit", std::move(targets)));
  return true;
}

bool ExpertController::Linear(const Observation& obs, const Eigen::Isometry3d& world_T_tcp, double speed_mps) {
  Vector7d q = obs.robot.q;
  if (std::optional<Vector7d> qc = arm_.Solve(executor_.arm_target(), q, seed_ + queries_++)) q = *qc;
  std::vector<Eigen::Isometry3d> targets;
  if (!LinearPath(executor_.arm_target(), world_T_base_.inverse() * world_T_tcp, q, speed_mps, &targets, &q))
    return false;
  executor_.Push(Primitive::Move("linear", std::move(targets)));
  return true;
}

bool ExpertController::LinearPath(const Eigen::Isometry3d& from, const Eigen::Isometry3d& to, const Vector7d& q_from,
                                  double speed_mps, std::vector<Eigen::Isometry3d>* targets, Vector7d* q_to) {
  const double distance = (to.translation() - from.translation()).norm();
  const double angle = Eigen::AngleAxisd(from.linear().transpose() * to.linear()).angle();
  const int n = std::max(
      2, static_cast<int>(std::ceil(std::max(distance / options_.linear_step_m, angle / options_.linear_step_rad))));
  const Eigen::Quaterniond q0(from.linear()), q1(to.linear());
  std::vector<Vector7d> path{q_from};
  std::vector<Eigen::Vector3d> tcp{from.translation()};
  for (int k = 1; k <= n; ++k) {
    const double s = static_cast<double>(k) / n;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = (1 - s) * from.translation() + s * to.translation();
    pose.linear() = q0.slerp(s, q1).toRotationMatrix();
    const std::optional<Vector7d> q = arm_.Solve(pose, path.back(), seed_ + queries_++);
    if (!q || (*q - path.back()).cwiseAbs().maxCoeff() > options_.max_joint_jump_rad)
      return false;  // unreachable or a branch jump
    path.push_back(*q);
    tcp.push_back(pose.translation());
  }
  TimingLimits limits;
  limits.max_velocity = arm_.max_velocity() * options_.linear_velocity_scale;
  limits.max_acceleration = ArmModel::MaxAcceleration() * options_.linear_accel_scale;
  limits.max_tcp_speed_mps = speed_mps;
  limits.max_tcp_accel_mps2 = options_.linear_tcp_accel_mps2;
  for (const Vector7d& q : TimeParameterize(path, limits, 1.0 / options_.control_rate_hz, &tcp))
    targets->push_back(arm_.FK(q));
  *q_to = path.back();
  return true;
}

Eigen::Isometry3d ExpertController::SlantedHover(const Observation& obs, const Eigen::Isometry3d& end_world,
                                                 const Eigen::Isometry3d& hover_world) {
  const Eigen::Vector2d offset = style_->ApproachOffset();
  for (const double scale : {1.0, 0.5}) {
    Eigen::Isometry3d candidate = hover_world;
    candidate.translation().head<2>() += scale * offset;
    if (SegmentFree(obs, candidate, end_world, options_.segment_check_short_m)) {
      style_events_.push_back("slanted approach, " + Mm(scale * offset.norm()) + " aside");
      return candidate;
    }
  }
  style_events_.push_back("straight approach (a slanted one would not clear)");
  return hover_world;  // straight down, as the robot expert comes
}

bool ExpertController::SegmentFree(const Observation& obs, const Eigen::Isometry3d& from_world,
                                   const Eigen::Isometry3d& to_world, double short_m) {
  const Eigen::Isometry3d base_T_world = world_T_base_.inverse();
  const double length = (to_world.translation() - from_world.translation()).norm();
  if (length <= short_m) return true;
  const int n = std::max(1, static_cast<int>(std::ceil((length - short_m) / options_.segment_check_step_m)));
  const Eigen::Quaterniond r0(from_world.linear()), r1(to_world.linear());
  Vector7d q = obs.robot.q;
  for (int k = 0; k <= n; ++k) {
    const double s = (length - short_m) / length * k / n;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = (1 - s) * from_world.translation() + s * to_world.translation();
    pose.linear() = r0.slerp(s, r1).toRotationMatrix();
    const std::optional<Vector7d> qk = arm_.Solve(base_T_world * pose, q, seed_ + queries_++);
    if (!qk || (k > 0 && (*qk - q).cwiseAbs().maxCoeff() > options_.max_joint_jump_rad) ||
        !truth_->ArmCollisionFree(*qk, {}))
      return false;
    q = *qk;
  }
  return true;
}

void ExpertController::AddPathNoise(const Vector7d& q_start, std::vector<Eigen::Isometry3d>* targets) {
  if (targets->size() < 3) return;
  const PathNoise noise = style_->TransitNoise();
  const Eigen::Matrix3d base_R_world = world_T_base_.linear().transpose();
  const double dt = 1.0 / options_.control_rate_hz;
  const double n = static_cast<double>(targets->size());
  // Each target must stay reachable from the one before (the backend solves the same IK
  // from the previous solution) and the arm clear, checked every third target where the path
  // moved by more than a millimetre (elsewhere it is the planned path, which may start against
  // a just-released object); otherwise the waviness is halved, then dropped.
  for (const double scale : {1.0, 0.5}) {
    std::vector<Eigen::Isometry3d> wavy = *targets;
    Vector7d q = q_start;
    bool ok = true;
    for (std::size_t i = 0; ok && i < wavy.size(); ++i) {
      const double t = dt * static_cast<double>(i + 1);
      const Eigen::Vector3d offset = scale * (base_R_world * noise.Offset(t, (i + 1) / n));
      wavy[i].translation() += offset;
      const std::optional<Vector7d> qi = arm_.Solve(wavy[i], q, seed_ + queries_++);
      const bool check = i % 3 == 0 && offset.norm() > 1e-3;
      ok = qi && (*qi - q).cwiseAbs().maxCoeff() < options_.max_joint_jump_rad &&
           (!check || truth_->ArmCollisionFree(*qi, {}));
      if (ok) q = *qi;
    }
    if (ok) {
      *targets = std::move(wavy);
      if (scale < 1) style_events_.push_back("transit waviness halved to clear");
      return;
    }
  }
  style_events_.push_back("transit without waviness (a wavy one would not clear)");
}

}  // namespace tts::controllers::expert
