#include "controllers/tts/tts_controller.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "common/config/data_path.h"
#include "common/relations/vocabulary.h"
#include "controllers/tts/perception/object_estimate.h"
#include "controllers/tts/policy/release_spot.h"

namespace tts::controllers::tts_loop {
namespace {

// The TCP this near the start pose (or a look pose) has reached it.
constexpr double kPoseReachedM = 0.02;

}  // namespace

TtsController::TtsController(const TtsOptions& options) : options_(options), planning_(options.planning) {
  tracker_ = track::TrackPredictor::Load(config::ResolveDataPath(options_.track_checkpoint));
  policy_ = policy::ActionPolicy::Load(config::ResolveDataPath(options_.policy_checkpoint));
  const auto& net = policy_->config().network;
  if (net.track_prior && (tracker_->config().network.max_points != net.track_points ||
                          tracker_->config().network.horizon != net.track_horizon))
    throw std::runtime_error(options_.track_checkpoint + ": its " +
                             std::to_string(tracker_->config().network.max_points) + " points over " +
                             std::to_string(tracker_->config().network.horizon) + " steps do not fit the policy " +
                             options_.policy_checkpoint + " (" + std::to_string(net.track_points) + " over " +
                             std::to_string(net.track_horizon) + ")");
  waypoints_ = net.output != "chunk";
  policy::WaypointFollowerOptions follow;
  follow.control_period_s = 1.0 / specs().control_rate_hz;
  follow.max_speed_mps = options_.waypoint_speed_mps;
  follow.gripper_gate_m = options_.waypoint_gate_m;
  follow.lead_m = options_.waypoint_lead_m;
  follower_ = policy::WaypointFollower(follow);
  tcp_latch_ = policy::WaypointLatch(options_.waypoint_gate_m);
}

ControllerSpecs TtsController::specs() const {
  ControllerSpecs s;
  s.name = "tts";
  s.privileged = false;
  s.needs_segmentation = true;  // the perception stand-in
  s.camera_width = s.camera_height = policy_->config().network.image_px;
  s.control_rate_hz = 15.0;
  return s;
}

void TtsController::Reset(const EpisodeInfo& episode, const GroundTruth* /*ground_truth: never given*/) {
  planning_.Reset(episode.seed);
  chunks_.clear();
  pursued_.reset();
  relation_from_ = 0;
  last_.reset();
  unseen_ = false;
  look_timer_ = policy::LookTimer(std::lround(options_.look_again_s * specs().control_rate_hz));
  look_pose_ = 0;
  look_since_ = -1;
  anchors_ = policy::Anchors{};
  y_remembered_.reset();
  waypoint_.reset();
  follower_started_ = false;
  grip_closed_ = false;
  grip_changed_xy_.reset();
  tcp_reached_at_change_ = 0;
  steps_ = stall_since_ = 0;
  last_follow_ = -2;
  recovering_ = false;
  anchor_ = -1;
  tcp_latch_ = policy::WaypointLatch(options_.waypoint_gate_m);
}

std::vector<policy::PolicyAction> TtsController::PredictChunk(const Observation& obs, const Triplet& subgoal,
                                                              StepReport* report) {
  const auto& net = policy_->config().network;
  const policy::SubgoalSpec spec{subgoal.subject, subgoal.object, relation_from_, relations::Code(subgoal.relation)};
  const auto& instances = planning_.instances();
  std::optional<track::TrackInput> track_in;
  std::optional<track::TrackOutput> track_out;
  if (net.track_prior) {
    track_in.emplace();
    for (int k = 0; k < track::kNumViews; ++k) {
      perception::Mask mx, my;
      policy::SubgoalMasks(obs.views[k], instances[k], spec, &mx, &my);
      track_in->views[k] = policy::SeedTrackView(obs.views[k], mx, my, net.track_points);
    }
    track_in->relation_from = spec.relation_from;
    track_in->relation_to = spec.relation_to;
    track_out = tracker_->Predict(*track_in);
    for (int k = 0; k < track::kNumViews; ++k) {
      const auto& vi = track_in->views[k];
      const auto& vo = track_out->views[k];
      for (int q = 0; q < vi.points(); ++q) {
        if (!vi.present[q]) continue;
        DrawnTrack d{k, vi.role[q], {vi.uv[2 * q], vi.uv[2 * q + 1]}};
        for (int h = 0; h < vo.horizon; ++h) {
          d.uv.push_back(vo.uv[2 * (static_cast<size_t>(q) * vo.horizon + h)]);
          d.uv.push_back(vo.uv[2 * (static_cast<size_t>(q) * vo.horizon + h) + 1]);
        }
        report->tracks.push_back(std::move(d));
      }
    }
  }
  policy::PolicyInput in =
      policy::BuildPolicyInput(obs.views, instances, obs.robot, spec, net.image_px, track_in ? &*track_in : nullptr,
                               track_out ? &*track_out : nullptr, net.object_estimates,
                               net.y_estimate == "third_person");
  const policy::HandPhase hand = Hand(obs.robot);
  const policy::PhaseMaskOptions phase = PhaseOptions();
  const bool anchored = net.output == "anchored";
  const bool phase_mask = anchored && options_.phase_mask;
  // Where the anchors are perceived now: every chunk step's waypoint is decoded against them.
  anchors_ = anchored ? policy::AnchorsOf(obs.robot.base_T_tcp, in.objects) : policy::Anchors{};
  if (anchored && options_.y_remember_near_m > 0) RememberY(obs.robot);
  const policy::Anchors& anchors = anchors_;
  if (phase_mask) in.anchors_allowed = policy::PhaseAnchors(anchors, hand, phase);
  const std::vector<float> out = policy_->Predict(in);
  std::vector<policy::PolicyAction> chunk;
  const int step = policy::StepSize(net);
  for (int k = 0; k < net.chunk; ++k) {
    const float* o = &out[static_cast<size_t>(k) * step];
    if (anchored) {
      chunk.push_back(policy::DecodeAnchored(anchors, o));
      const int cls = static_cast<int>(std::lround(o[0]));  // DecodeAnchored checked it
      if (policy::AnchorOfClass(cls) == policy::kAnchorX && !follower_.closed() &&
          chunk.back().gripper_width_m < options_.grasp_close_below_m)
        chunk.back().gripper_width_m = 0.0;
      if (options_.release_open_above_m > 0 && policy::AnchorOfClass(cls) == policy::kAnchorY && follower_.closed() &&
          chunk.back().gripper_width_m > options_.release_open_above_m)
        chunk.back().gripper_width_m = follower_.options().open_width_m;
      if (options_.release_clear_m > 0 && policy::AnchorOfClass(cls) == policy::kAnchorY && follower_.closed())
        SpreadRelease(obs, spec, in, &chunk.back());
      if (options_.grasp_below_top_m > 0 && policy::AnchorOfClass(cls) == policy::kAnchorX &&
          chunk.back().gripper_width_m < follower_.options().close_below_m) {
        double& z = chunk.back().base_T_tcp_target.translation().z();
        z = std::min(z, anchors.position[policy::kAnchorX].z() - options_.grasp_below_top_m);
      }
      if (options_.grasp_across_long_above > 0 && policy::AnchorOfClass(cls) == policy::kAnchorX &&
          anchors.long_strength_x >= options_.grasp_across_long_above) {
        const double yaw = policy::TcpYaw(chunk.back().base_T_tcp_target.rotation());
        chunk.back().base_T_tcp_target.linear() =
            policy::TopDownRotation(policy::AcrossLongSide(yaw, anchors.long_yaw_x));
      }
      if (options_.grip_at_anchors)
        policy::KeepGripUnlessAtAnchor(policy::AnchorOfClass(cls), follower_.closed(),
                                       follower_.options().close_below_m, follower_.options().open_width_m,
                                       &chunk.back());
      if (phase_mask && policy::HoldingNothing(hand, phase) && !follower_.waiting_for_gripper())
        chunk.back().gripper_width_m = follower_.options().open_width_m;
      if (cls != anchor_) {
        static const char* kNames[] = {"the TCP", "x", "y"};
        report->events.push_back(std::string("policy: the waypoint against ") + kNames[policy::AnchorOfClass(cls)] +
                                 (cls >= policy::kNumAnchors ? " (the gripper acts there)" : ""));
        anchor_ = cls;
      }
    } else {
      chunk.push_back(policy::DecodeAction(obs.robot.base_T_tcp, o, waypoints_));
    }
  }
  return chunk;
}

Action TtsController::Ensemble() const {
  // chunks_ oldest first; the front element of each is this step's prediction.
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Matrix3d r = Eigen::Matrix3d::Zero();
  double width = 0, total = 0;
  const size_t n = options_.ensemble ? chunks_.size() : 1;
  for (size_t i = 0; i < n; ++i) {
    const auto& a = options_.ensemble ? chunks_[i].front() : chunks_.back().front();
    const double w = std::exp(-options_.ensemble_m * static_cast<double>(i));
    p += w * a.base_T_tcp_target.translation();
    r += w * a.base_T_tcp_target.linear();
    width += w * a.gripper_width_m;
    total += w;
  }
  // The mean rotation: the first two columns of the weighted sum, orthonormalized.
  const std::array<float, 6> r6 = policy::RotationTo6d(r / total);
  Action action;
  action.base_T_tcp_target.linear() = policy::RotationFrom6d(r6.data());
  action.base_T_tcp_target.translation() = p / total;
  action.gripper_width_m = width / total;
  return action;
}

Action TtsController::FollowWaypoint(const policy::PolicyAction& predicted, const robots::RobotState& robot,
                                     StepReport* report) {
  if (!follower_started_) {
    follower_.Reset(robot);
    follower_started_ = true;
    home_ = robot.base_T_tcp;
  }
  const Eigen::Vector3d tcp = robot.base_T_tcp.translation();
  if (steps_ != last_follow_ + 1 || (tcp - stall_anchor_).norm() > options_.stall_radius_m) {
    stall_anchor_ = tcp;  // moved (or the policy was paused: waiting for the scale)
    stall_since_ = steps_;
  }
  last_follow_ = steps_;
  const double still_s = static_cast<double>(steps_ - stall_since_) / specs().control_rate_hz;
  if (!recovering_ && options_.stall_s > 0 && still_s >= options_.stall_s && !follower_.waiting_for_gripper()) {
    recovering_ = true;
    char event[128];
    std::snprintf(event, sizeof event, "policy: the TCP stayed within %.1f cm for %.1f s: back to the start pose",
                  100 * options_.stall_radius_m, options_.stall_s);
    report->events.push_back(event);
  }
  if (recovering_) {
    if ((tcp - home_.translation()).norm() < kPoseReachedM) {
      recovering_ = false;
      stall_anchor_ = tcp;
      stall_since_ = steps_;
    } else {
      return follower_.Step(PoseStep(robot, home_), robot);
    }
  }
  const double a = waypoint_ ? options_.waypoint_smoothing : 1.0;
  if (!waypoint_) waypoint_ = predicted;
  policy::PolicyAction& w = *waypoint_;
  w.base_T_tcp_target.translation() =
      a * predicted.base_T_tcp_target.translation() + (1 - a) * w.base_T_tcp_target.translation();
  const Eigen::Quaterniond from(w.base_T_tcp_target.rotation()), to(predicted.base_T_tcp_target.rotation());
  w.base_T_tcp_target.linear() = from.slerp(a, to).toRotationMatrix();
  w.gripper_width_m = a * predicted.gripper_width_m + (1 - a) * w.gripper_width_m;
  if (options_.waypoint_top_down) {
    // Only the yaw: a relative rotation's small tilts would otherwise add up from step to step.
    w.base_T_tcp_target.linear() = policy::TopDownRotation(policy::TcpYaw(w.base_T_tcp_target.rotation()));
  }
  return follower_.Step(w, robot);
}

policy::HandPhase TtsController::Hand(const robots::RobotState& robot) const {
  return {follower_.closed(), robot.gripper_width_m, robot.base_T_tcp.translation().head<2>(), grip_changed_xy_,
          tcp_latch_.reached() - tcp_reached_at_change_};
}

policy::PhaseMaskOptions TtsController::PhaseOptions() const {
  return {options_.phase_near_m, options_.phase_empty_below_m, options_.phase_one_tcp_waypoint,
          options_.phase_one_lift};
}

void TtsController::Approach(const robots::RobotState& robot, policy::PolicyAction* next) const {
  const int anchor = policy::AnchorOfClass(anchor_);
  // Down onto x with the hand open, onto y holding x; the lift and the retreat (the TCP) as given.
  if (anchor == policy::kAnchorTcp || (anchor == policy::kAnchorX) == follower_.closed()) return;
  const policy::ApproachOptions approach{options_.approach_within_m, options_.approach_clear_m};
  const policy::ApproachTarget target = policy::ApproachFromAbove(
      robot.base_T_tcp.translation(), next->base_T_tcp_target.translation(), anchors_.position[anchor].z(), approach);
  next->base_T_tcp_target.translation() = target.position;
  // Not there yet: no grasp or release on the way.
  if (!target.descending) next->gripper_width_m = follower_.held_opening();
}

void TtsController::RememberY(const robots::RobotState& robot) {
  if (!follower_.closed() || !anchors_.seen[policy::kAnchorY]) {
    y_remembered_.reset();
    return;
  }
  Eigen::Vector3d& y = anchors_.position[policy::kAnchorY];
  const Eigen::Vector2d tcp = robot.base_T_tcp.translation().head<2>();
  const bool near = (tcp - (y_remembered_ ? *y_remembered_ : y).head<2>()).norm() < options_.y_remember_near_m;
  if (near && y_remembered_)
    y = *y_remembered_;
  else if (!near)
    y_remembered_ = y;
}

void TtsController::ReleaseBelow(const robots::RobotState& robot, policy::PolicyAction* next) const {
  // Over y (within approach_within_m, xy) at or below the release waypoint: open where the TCP
  // is. The follower opens only within waypoint_gate_m of the waypoint; the policy's release
  // waypoint over a box sat 2.5 cm above the hand pressing the cube down (dpp_seen seed 5103,
  // a development seed: held over the box for 108 s).
  if (options_.release_open_above_m <= 0 || anchor_ < 0 || policy::AnchorOfClass(anchor_) != policy::kAnchorY ||
      !follower_.closed() || next->gripper_width_m < follower_.options().close_below_m)
    return;
  const Eigen::Vector3d tcp = robot.base_T_tcp.translation();
  const Eigen::Vector3d w = next->base_T_tcp_target.translation();
  if ((tcp - w).head<2>().norm() <= std::max(options_.approach_within_m, options_.waypoint_gate_m) &&
      tcp.z() <= w.z() + options_.waypoint_gate_m)
    next->base_T_tcp_target.translation() = tcp;
}

void TtsController::SpreadRelease(const Observation& obs, const policy::SubgoalSpec& spec,
                                  const policy::PolicyInput& in, policy::PolicyAction* next) const {
  const auto& instances = planning_.instances();
  const perception::ObjectEstimate& y = in.estimates[1];
  if (!y.seen) return;
  const policy::TopRectangle top{y.top_centre.head<2>(), y.yaw2_rad, y.half_long_m, y.half_short_m};
  std::vector<std::string> labels;
  for (const auto& view : instances)
    for (const auto& inst : view)
      if (inst.label != spec.subject && inst.label != spec.object && inst.label != relations::kGripper &&
          std::find(labels.begin(), labels.end(), inst.label) == labels.end())
        labels.push_back(inst.label);
  std::vector<Eigen::Vector2d> others;
  for (const std::string& label : labels) {
    const perception::ObjectEstimate o = perception::EstimateObject(obs.views, instances, label);
    if (o.seen) others.push_back(o.top_centre.head<2>());
  }
  const policy::ReleaseSpotOptions spot_options{options_.release_clear_m};
  // x's half side, as perceived in the hand (bounded: the eye-in-hand view close up can make it
  // look larger or smaller than any object of the three families; 2 cm, a weight's, unseen).
  const perception::ObjectEstimate& x = in.estimates[0];
  const double x_half = x.seen ? std::clamp(x.half_long_m, 0.01, 0.05) : 0.02;
  const auto spot = policy::ReleaseSpot(top, x_half, policy::Occupants(top, others, spot_options), spot_options);
  if (spot) next->base_T_tcp_target.translation().head<2>() = *spot;
}

bool TtsController::LookAgain(const robots::RobotState& robot, StepReport* report) {
  if (!look_timer_.looking() || !follower_started_) return false;
  if (look_timer_.started()) {
    char event[128];
    std::snprintf(event, sizeof event, "perception: not perceived for %.1f s: back to the start pose to look again",
                  options_.look_again_s);
    report->events.push_back(event);
    look_pose_ = 0;
    look_since_ = -1;
  }
  // The start pose, then (look_scan_m) the same pose that far to the left and to the right, each
  // held look_again_s once reached: the start pose itself may hide what the arm last pushed.
  const int poses = options_.look_scan_m > 0 ? 3 : 1;
  static const double kSide[] = {0.0, 1.0, -1.0};
  Eigen::Isometry3d pose = home_;
  pose.translation().y() += kSide[look_pose_] * options_.look_scan_m;
  if ((robot.base_T_tcp.translation() - pose.translation()).norm() < kPoseReachedM && look_since_ < 0)
    look_since_ = steps_;
  if (look_since_ >= 0 &&
      static_cast<double>(steps_ - look_since_) / specs().control_rate_hz >= options_.look_again_s) {
    look_pose_ = (look_pose_ + 1) % poses;
    look_since_ = -1;
  }
  last_ = follower_.Step(PoseStep(robot, pose), robot);
  return true;
}

policy::PolicyAction TtsController::PoseStep(const robots::RobotState& robot, const Eigen::Isometry3d& pose) const {
  policy::PolicyAction to{pose, follower_.held_opening()};
  if (options_.approach_within_m > 0) {
    // Up first, then across: a straight line from low over the table pushes what lies on it
    // towards the robot (dpp_perturbed: snatched cubes pushed off the table).
    const policy::ApproachOptions up{options_.approach_within_m, 0.0};
    to.base_T_tcp_target.translation() =
        policy::ApproachFromAbove(robot.base_T_tcp.translation(), pose.translation(), pose.translation().z(), up)
            .position;
  }
  return to;
}

Action TtsController::Step(const Observation& obs, StepReport* report) {
  ++steps_;
  planning_.Step(obs, report);
  const std::optional<Triplet>& subgoal = planning_.subgoal();
  report->subgoal = subgoal;
  const std::optional<Triplet> pursue = subgoal ? subgoal : pursued_;
  if (pursue != pursued_) {
    // A new subgoal: its r is the relation perceived now; earlier chunks were for another one.
    chunks_.clear();
    waypoint_.reset();
    tcp_latch_.Reset();
    y_remembered_.reset();
    const int code = planning_.RelationCode(pursue->subject, pursue->object);
    relation_from_ = code >= 0 ? code : relations::Code(relations::kApart);
    pursued_ = pursue;
  }
  if (!pursue || planning_.failed() || planning_.goal_holds()) {
    // Nothing to pursue yet, or the goal holds (the demos show nothing after it, and a policy
    // run on the last subgoal goes back to it and disturbs it): hold the last target (or
    // where the arm is).
    if (last_) return *last_;
    Action hold;
    hold.base_T_tcp_target = obs.robot.base_T_tcp;
    hold.gripper_width_m = obs.robot.gripper_width_m;
    return hold;
  }
  // Whether the subgoal's instances are perceived at all (the failure taxonomy reads these).
  bool seen_x = false, seen_y = false;
  for (const auto& view : planning_.instances())
    for (const auto& inst : view) {
      seen_x = seen_x || inst.label == pursue->subject;
      seen_y = seen_y || inst.label == pursue->object;
    }
  if ((!seen_x || !seen_y) != unseen_) {
    unseen_ = !seen_x || !seen_y;
    report->events.push_back(
        "perception: " + pursue->ToString() +
        (unseen_ ? std::string(": ") + (seen_x ? pursue->object : pursue->subject) + " not perceived in either view"
                 : ": perceived again"));
  }
  // Lost: y unseen, or x unseen and not in the hand (held, the fingers and the hand hide it).
  const bool holding = follower_started_ && policy::Holding(Hand(obs.robot), PhaseOptions());
  look_timer_.Step(!seen_y || (!seen_x && !holding));
  if (waypoints_) {
    if (follower_started_ && follower_.closed() != grip_closed_) {
      grip_closed_ = follower_.closed();
      grip_changed_xy_ = obs.robot.base_T_tcp.translation().head<2>();
      tcp_reached_at_change_ = tcp_latch_.reached();
    }
    if (LookAgain(obs.robot, report)) return *last_;
    policy::PolicyAction next = PredictChunk(obs, *pursue, report).front();
    if (anchor_ >= 0 && policy::AnchorOfClass(anchor_) == policy::kAnchorTcp && options_.latch_tcp_waypoints) {
      next = tcp_latch_.Follow(next, obs.robot.base_T_tcp.translation());
    } else {
      tcp_latch_.Reset();
    }
    if (anchor_ >= 0 && options_.approach_within_m > 0) Approach(obs.robot, &next);
    ReleaseBelow(obs.robot, &next);
    if (options_.phase_mask && options_.open_empty_here && !follower_.waiting_for_gripper())
      policy::OpenEmptyHandHere(Hand(obs.robot), PhaseOptions(), obs.robot.base_T_tcp.translation(),
                                follower_.options().open_width_m, &next);
    last_ = FollowWaypoint(next, obs.robot, report);
    return *last_;
  }
  chunks_.push_back(PredictChunk(obs, *pursue, report));
  const Action action = Ensemble();
  // Age the chunks: drop this step's prediction of each, and chunks with nothing left.
  for (auto& c : chunks_) c.erase(c.begin());
  while (!chunks_.empty() && chunks_.front().empty()) chunks_.pop_front();
  last_ = action;
  return action;
}

}  // namespace tts::controllers::tts_loop
