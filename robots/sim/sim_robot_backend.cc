#include "robots/sim/sim_robot_backend.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tts::robots {
namespace {

// One tick of a per-joint trajectory toward `goal` within |v| <= v_max and |a| <= a_max: it
// accelerates, cruises and brakes so as to stop at the goal.
void TrackStep(double goal, double v_max, double a_max, double dt, double* q, double* v) {
  const double e = goal - *q;
  const double stop_speed = std::sqrt(2.0 * a_max * std::abs(e));
  const double v_des = std::copysign(std::min({v_max, stop_speed, std::abs(e) / dt}), e);
  *v += std::clamp(v_des - *v, -a_max * dt, a_max * dt);
  *q += *v * dt;
}

}  // namespace

SimRobotBackend::SimRobotBackend(BulletRobot* robot, const SimBackendOptions& options)
    : robot_(robot),
      options_(options),
      ik_(KinematicChain(robot->description(), options.base_link, options.tcp_link), options.ik) {
  const RobotDescription& d = robot_->description();
  const KinematicChain& chain = ik_.chain();
  if (chain.num_joints() != 7)
    throw std::invalid_argument(d.source + ": the sim backend drives 7 arm joints, the chain " +
                                options.base_link + " -> " + options.tcp_link + " has " +
                                std::to_string(chain.num_joints()));
  for (int i = 0; i < 7; ++i) {
    arm_joint_[i] = d.JointIndex(chain.joint_names()[i]);
    lower_[i] = chain.lower_limits()[i];
    upper_[i] = chain.upper_limits()[i];
    max_velocity_[i] = chain.max_velocities()[i];
  }
  finger_joint_ = d.JointIndex(options.finger_joint);
  for (size_t j = 0; j < d.joints.size(); ++j)
    if (d.joints[j].mimic && d.joints[j].mimic->joint == finger_joint_) finger_follower_ = static_cast<int>(j);
  Reset(PandaReadyPose(), 0.08);
}

void SimRobotBackend::Reset(const Vector7d& q, double gripper_width_m) {
  for (int i = 0; i < 7; ++i) robot_->ResetJoint(arm_joint_[i], std::clamp(q[i], lower_[i], upper_[i]));
  for (int i = 0; i < 7; ++i) q_goal_[i] = robot_->JointPosition(arm_joint_[i]);
  q_ref_ = q_goal_;
  dq_ref_.setZero();
  robot_->ResetJoint(finger_joint_, gripper_width_m / 2);
  finger_goal_ = finger_ref_ = robot_->JointPosition(finger_joint_);
  gripper_mode_ = GripperMode::kIdle;
}

double SimRobotBackend::Width() const {
  const double a = robot_->JointPosition(finger_joint_);
  return finger_follower_ >= 0 ? a + robot_->JointPosition(finger_follower_) : 2 * a;
}

RobotState SimRobotBackend::ReadState() const {
  RobotState s;
  s.time_s = time_s_;
  for (int i = 0; i < 7; ++i) {
    s.q[i] = robot_->JointPosition(arm_joint_[i]);
    s.dq[i] = robot_->JointVelocity(arm_joint_[i]);
  }
  s.base_T_tcp = ik_.chain().FK(s.q);
  s.gripper_width_m = Width();
  s.gripper_busy = gripper_mode_ == GripperMode::kMoving || gripper_mode_ == GripperMode::kGrasping;
  s.grasp_detected = gripper_mode_ == GripperMode::kHolding && s.gripper_width_m >= grasp_width_ - eps_inner_ &&
                     s.gripper_width_m <= grasp_width_ + eps_outer_;
  return s;
}

void SimRobotBackend::CommandJoints(const Vector7d& q_target) {
  q_goal_ = q_target.cwiseMax(lower_).cwiseMin(upper_);
}

bool SimRobotBackend::CommandTcp(const Eigen::Isometry3d& base_T_tcp_target) {
  // Seeded from the current goal so that successive targets stay on one IK branch.
  const IkResult r = ik_.Solve(base_T_tcp_target, Eigen::VectorXd(q_goal_), /*seed=*/0);
  if (!r.success) return false;
  q_goal_ = r.q;
  return true;
}

void SimRobotBackend::GripperMove(double width_m, double speed_mps) {
  const Joint& f = robot_->description().joints[finger_joint_];
  finger_goal_ = std::clamp(width_m / 2, f.lower, f.upper);
  finger_speed_ = std::max(speed_mps / 2, 1e-3);
  finger_ref_ = robot_->JointPosition(finger_joint_);
  finger_ref_velocity_ = 0.0;
  gripper_mode_ = GripperMode::kMoving;
  stalled_for_s_ = mode_time_s_ = 0;
}

void SimRobotBackend::GripperGrasp(double width_m, double speed_mps, double force_n,
                                   double epsilon_inner_m, double epsilon_outer_m) {
  grasp_width_ = width_m;
  eps_inner_ = epsilon_inner_m;
  eps_outer_ = epsilon_outer_m;
  grasp_force_n_ = std::clamp(force_n, 0.0, options_.gripper_max_force_n);
  finger_speed_ = std::max(speed_mps / 2, 1e-3);
  gripper_mode_ = GripperMode::kGrasping;
  stalled_for_s_ = mode_time_s_ = 0;
}

void SimRobotBackend::GripperStop() {
  finger_goal_ = finger_ref_ = robot_->JointPosition(finger_joint_);
  gripper_mode_ = GripperMode::kIdle;
}

void SimRobotBackend::Servo(double dt) {
  ServoArm(dt);
  ServoGripper(dt);
  time_s_ += dt;
}

void SimRobotBackend::ServoArm(double dt) {
  for (int i = 0; i < 7; ++i) {
    const Joint& joint = robot_->description().joints[arm_joint_[i]];
    TrackStep(q_goal_[i], max_velocity_[i] * options_.velocity_scale,
              options_.max_acceleration[i] * options_.acceleration_scale, dt, &q_ref_[i], &dq_ref_[i]);
    robot_->SetMotor(arm_joint_[i], q_ref_[i], dq_ref_[i], options_.arm_kp, options_.arm_kd, joint.max_effort);
  }
}

void SimRobotBackend::ServoGripper(double dt) {
  mode_time_s_ += dt;
  // Stalled: the width has stayed within a band for a while (contact jitter makes the
  // instantaneous finger speed a poor signal on curved objects).
  const double width = Width();
  if (std::abs(width - stall_width_) > options_.finger_stall_band_m) {
    stall_width_ = width;
    stalled_for_s_ = 0.0;
  } else {
    stalled_for_s_ += dt;
  }
  const bool stalled = mode_time_s_ > options_.finger_stall_time_s && stalled_for_s_ > options_.finger_stall_time_s;
  switch (gripper_mode_) {
    case GripperMode::kMoving: {
      TrackStep(finger_goal_, finger_speed_, options_.finger_acceleration_mps2, dt, &finger_ref_, &finger_ref_velocity_);
      robot_->SetMotor(finger_joint_, finger_ref_, finger_ref_velocity_, 0.2, 1.0, options_.gripper_move_force_n);
      const bool arrived = std::abs(robot_->JointPosition(finger_joint_) - finger_goal_) < 2.5e-4;
      if (arrived || (stalled && finger_ref_ == finger_goal_)) gripper_mode_ = GripperMode::kIdle;
      break;
    }
    case GripperMode::kIdle:
      robot_->SetMotor(finger_joint_, finger_ref_, 0.0, 0.2, 1.0, options_.gripper_move_force_n);
      break;
    case GripperMode::kGrasping:
    case GripperMode::kHolding:
    {
      // Pure velocity control closing the fingers, its force capped at the grasp force: once
      // the pads touch, they squeeze with that force. Closed on nothing, the fingers are held
      // just off their lower limit instead: Bullet's one-sided limit rows, fighting a motor
      // and the finger gear at once, let the fingers through (seen at 40 N).
      const double lower = robot_->description().joints[finger_joint_].lower;
      if (robot_->JointPosition(finger_joint_) < lower + 5e-4)
        robot_->SetMotor(finger_joint_, lower + 2e-4, 0.0, 0.2, 1.0, grasp_force_n_);
      else
        robot_->SetMotor(finger_joint_, 0.0, -finger_speed_, 0.0, 1.0, grasp_force_n_);
      if (gripper_mode_ == GripperMode::kGrasping && stalled) gripper_mode_ = GripperMode::kHolding;
      finger_ref_ = robot_->JointPosition(finger_joint_);
      break;
    }
  }
}

}  // namespace tts::robots
