#include "robots/safety/safe_backend.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace tts::robots {
namespace {

std::string Vec(const Eigen::Ref<const Eigen::VectorXd>& v) {
  std::ostringstream s;
  s.precision(4);
  s << "[";
  for (int i = 0; i < v.size(); ++i) s << (i ? ", " : "") << v[i];
  s << "]";
  return s.str();
}

bool IsRotation(const Eigen::Matrix3d& r) {
  return (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-6 && r.determinant() > 0;
}

}  // namespace

SafeBackend::SafeBackend(RobotBackend* inner, InverseKinematics ik, SafetyLimits limits, double control_period_s)
    : inner_(inner), ik_(std::move(ik)), limits_(std::move(limits)), period_s_(control_period_s) {
  if (ik_.chain().num_joints() != 7)
    throw std::invalid_argument("safety layer: expected a 7-joint arm, the IK chain has " +
                                std::to_string(ik_.chain().num_joints()));
  if (!(period_s_ > 0)) throw std::invalid_argument("safety layer: the control period must be positive");
  const RobotState s = inner_->ReadState();
  q_goal_ = s.q;
  tcp_goal_ = ik_.chain().FK(q_goal_);
  last_command_s_ = s.time_s;
}

void SafeBackend::Event(const std::string& kind, const std::string& detail) {
  events_.push_back({inner_->ReadState().time_s, kind, detail});
}

std::vector<SafetyEvent> SafeBackend::TakeEvents() {
  std::vector<SafetyEvent> out;
  out.swap(events_);
  return out;
}

double SafeBackend::Elapsed(double now_s) const { return std::max(period_s_, now_s - last_command_s_); }

void SafeBackend::SendJoints(const Vector7d& q, double now_s) {
  inner_->CommandJoints(q);
  q_goal_ = q;
  last_command_s_ = now_s;
  stopped_ = false;
}

void SafeBackend::CommandJoints(const Vector7d& q_target) {
  const RobotState s = inner_->ReadState();
  if (!q_target.allFinite()) {
    Event("refused_non_finite", "joint target " + Vec(q_target) + " is not finite; the arm keeps its target");
    return;
  }
  Vector7d q = q_target.cwiseMax(limits_.SafeLower()).cwiseMin(limits_.SafeUpper());
  if (q != q_target)
    Event("clipped_joint_margin", "joint target " + Vec(q_target) + " clipped into the joint margins: " + Vec(q));
  const Vector7d max_step = limits_.max_velocity * Elapsed(s.time_s);
  const Vector7d step = (q - q_goal_).cwiseMax(-max_step).cwiseMin(max_step);
  if (step != q - q_goal_) {
    q = q_goal_ + step;
    Event("clipped_joint_velocity", "joint target moves faster than the velocity limits; clipped to " + Vec(q));
  }
  const Eigen::Isometry3d tcp = ik_.chain().FK(q);
  const Eigen::Vector3d p = tcp.translation();
  if (p.z() < limits_.table_z_m + limits_.table_clearance_m) {
    Event("refused_table", "joint target " + Vec(q) + " puts the TCP at z " + std::to_string(p.z()) +
                               " m, under the table keep-out; refused");
    return;
  }
  if ((p.array() < limits_.workspace_min.array()).any() || (p.array() > limits_.workspace_max.array()).any()) {
    Event("refused_workspace",
          "joint target " + Vec(q) + " puts the TCP at " + Vec(p) + ", outside the workspace box; refused");
    return;
  }
  SendJoints(q, s.time_s);
  tcp_goal_ = tcp;
}

bool SafeBackend::CommandTcp(const Eigen::Isometry3d& target) {
  const RobotState s = inner_->ReadState();
  if (!target.matrix().allFinite()) {
    Event("refused_non_finite", "TCP target holds NaN or Inf; the arm keeps its target");
    return false;
  }
  if (!IsRotation(target.linear())) {
    Event("refused_bad_rotation", "TCP target's rotation is not orthonormal with determinant 1; refused");
    return false;
  }
  const Eigen::Vector3d from = tcp_goal_.translation();
  const double jump = (target.translation() - from).norm();
  const double turn = Eigen::AngleAxisd(tcp_goal_.linear().transpose() * target.linear()).angle();
  if (jump > limits_.max_jump_m || turn > limits_.max_jump_rad) {
    std::ostringstream d;
    d << "TCP target " << jump << " m / " << turn << " rad from the last accepted one (limits " << limits_.max_jump_m
      << " m / " << limits_.max_jump_rad << " rad); refused";
    Event("refused_jump", d.str());
    return false;
  }

  Eigen::Isometry3d safe = target;
  Eigen::Vector3d p = target.translation();
  const Eigen::Vector3d boxed = p.cwiseMax(limits_.workspace_min).cwiseMin(limits_.workspace_max);
  if (boxed != p) {
    Event("clipped_workspace", "TCP target " + Vec(p) + " outside the workspace box; clipped to " + Vec(boxed));
    p = boxed;
  }
  const double floor_z = limits_.table_z_m + limits_.table_clearance_m;
  if (p.z() < floor_z) {
    std::ostringstream d;
    d << "TCP target z " << p.z() << " m below the table keep-out (" << floor_z << " m); clipped";
    Event("clipped_table", d.str());
    p.z() = floor_z;
  }
  const double max_step = limits_.max_tcp_speed_mps * Elapsed(s.time_s);
  const Eigen::Vector3d step = p - from;
  if (step.norm() > max_step) {
    std::ostringstream d;
    d << "TCP target moves " << step.norm() / Elapsed(s.time_s) << " m/s (limit " << limits_.max_tcp_speed_mps
      << "); clipped";
    Event("clipped_tcp_speed", d.str());
    p = from + step * (max_step / step.norm());
  }
  safe.translation() = p;

  // Seeded from the last goal so that successive targets stay on one IK branch.
  const IkResult r = ik_.Solve(safe, Eigen::VectorXd(q_goal_), /*seed=*/0);
  if (!r.success) return false;
  Vector7d q = r.q;
  const Vector7d clipped = q.cwiseMax(limits_.SafeLower()).cwiseMin(limits_.SafeUpper());
  if (clipped != q) {
    Event("clipped_joint_margin", "IK solution " + Vec(q) + " clipped into the joint margins: " + Vec(clipped));
    q = clipped;
  }
  // A solution farther from the last goal than the joint velocity limits allow since the last
  // command (a fast move, or another IK branch) is scaled back along the way there, and the TCP
  // of that intermediate goal must stay out of the table and in the box.
  const Vector7d max_joint_step = limits_.max_velocity * Elapsed(s.time_s);
  const Vector7d joint_step = q - q_goal_;
  const double scale = (max_joint_step.array() / joint_step.cwiseAbs().array().max(1e-12)).minCoeff();
  if (scale < 1.0) {
    q = q_goal_ + joint_step * scale;
    const Eigen::Vector3d p_q = ik_.chain().FK(q).translation();
    if (p_q.z() < floor_z || (p_q.array() < limits_.workspace_min.array()).any() ||
        (p_q.array() > limits_.workspace_max.array()).any()) {
      Event("refused_joint_path", "on the way to IK solution " + Vec(r.q) + " the TCP would be at " + Vec(p_q) +
                                      ", under the table keep-out or outside the box; refused");
      return false;
    }
    std::ostringstream d;
    d << "IK solution " << Vec(r.q) << " needs " << 1.0 / scale
      << " times the joint velocity limits from the last goal; scaled back to " << Vec(q);
    Event("clipped_joint_velocity", d.str());
  }
  SendJoints(q, s.time_s);
  tcp_goal_ = safe;
  return true;
}

void SafeBackend::GripperMove(double width_m, double speed_mps) {
  if (!std::isfinite(width_m) || !std::isfinite(speed_mps)) {
    Event("refused_non_finite", "gripper move with a non-finite width or speed; refused");
    return;
  }
  inner_->GripperMove(width_m, speed_mps);
}

void SafeBackend::GripperGrasp(double width_m, double speed_mps, double force_n, double epsilon_inner_m,
                               double epsilon_outer_m) {
  if (!std::isfinite(width_m) || !std::isfinite(speed_mps) || !std::isfinite(force_n) ||
      !std::isfinite(epsilon_inner_m) || !std::isfinite(epsilon_outer_m)) {
    Event("refused_non_finite", "gripper grasp with a non-finite argument; refused");
    return;
  }
  inner_->GripperGrasp(width_m, speed_mps, force_n, epsilon_inner_m, epsilon_outer_m);
}

void SafeBackend::GripperStop() { inner_->GripperStop(); }

void SafeBackend::Stop(const std::string& kind, const std::string& detail) {
  const RobotState s = inner_->ReadState();
  const Vector7d q = s.q.cwiseMax(limits_.SafeLower()).cwiseMin(limits_.SafeUpper());
  inner_->CommandJoints(q);
  q_goal_ = q;
  tcp_goal_ = ik_.chain().FK(q);
  last_command_s_ = s.time_s;
  stopped_ = true;
  Event(kind, detail);
}

void SafeBackend::Watchdog() {
  if (stopped_) return;
  const double now = inner_->ReadState().time_s;
  const double silent = now - last_command_s_;
  if (silent > limits_.watchdog_missed_periods * period_s_ + 1e-9) {
    std::ostringstream d;
    d << "no command for " << silent << " s (" << limits_.watchdog_missed_periods << " periods of " << period_s_
      << " s allowed); the arm is stopped where it is";
    Stop("watchdog_stop", d.str());
  }
}

void SafeBackend::CheckState() {
  const RobotState s = inner_->ReadState();
  // Small tolerances: a servoed joint overshoots its reference by a little.
  const double q_tol = 1e-3;
  for (int i = 0; i < 7; ++i) {
    if (s.q[i] < limits_.q_lower[i] - q_tol || s.q[i] > limits_.q_upper[i] + q_tol) {
      Stop("state_violation", "joint " + std::to_string(i + 1) + " at " + std::to_string(s.q[i]) +
                                  " rad, outside its limits; the arm is stopped");
      return;
    }
    if (std::abs(s.dq[i]) > 1.1 * limits_.max_velocity[i]) {
      Stop("state_violation", "joint " + std::to_string(i + 1) + " moves at " + std::to_string(s.dq[i]) +
                                  " rad/s, over its velocity limit; the arm is stopped");
      return;
    }
  }
}

}  // namespace tts::robots
