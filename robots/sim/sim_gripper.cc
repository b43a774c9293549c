#include "robots/sim/sim_gripper.h"

#include <algorithm>
#include <cmath>

#include "robots/sim/track_step.h"

namespace tts::robots {

SimGripper::SimGripper(BulletRobot* robot, const SimGripperOptions& options) : robot_(robot), options_(options) {
  const RobotDescription& d = robot_->description();
  finger_joint_ = d.JointIndex(options.finger_joint);
  for (size_t j = 0; j < d.joints.size(); ++j)
    if (d.joints[j].mimic && d.joints[j].mimic->joint == finger_joint_) finger_follower_ = static_cast<int>(j);
}

void SimGripper::Reset(double width_m) {
  robot_->ResetJoint(finger_joint_, width_m / 2);
  finger_goal_ = finger_ref_ = robot_->JointPosition(finger_joint_);
  mode_ = Mode::kIdle;
}

double SimGripper::Width() const {
  const double a = robot_->JointPosition(finger_joint_);
  return finger_follower_ >= 0 ? a + robot_->JointPosition(finger_follower_) : 2 * a;
}

bool SimGripper::busy() const { return mode_ == Mode::kMoving || mode_ == Mode::kGrasping; }

bool SimGripper::GraspDetected(double width_m) const {
  return mode_ == Mode::kHolding && width_m >= grasp_width_ - eps_inner_ && width_m <= grasp_width_ + eps_outer_;
}

void SimGripper::ReportTo(RobotState* state) const {
  state->gripper_width_m = Width();
  state->gripper_busy = busy();
  state->grasp_detected = GraspDetected(state->gripper_width_m);
}

void SimGripper::Move(double width_m, double speed_mps) {
  const Joint& f = robot_->description().joints[finger_joint_];
  finger_goal_ = std::clamp(width_m / 2, f.lower, f.upper);
  finger_speed_ = std::max(speed_mps / 2, 1e-3);
  finger_ref_ = robot_->JointPosition(finger_joint_);
  finger_ref_velocity_ = 0.0;
  mode_ = Mode::kMoving;
  stalled_for_s_ = mode_time_s_ = 0;
}

void SimGripper::Grasp(double width_m, double speed_mps, double force_n, double epsilon_inner_m,
                       double epsilon_outer_m) {
  grasp_width_ = width_m;
  eps_inner_ = epsilon_inner_m;
  eps_outer_ = epsilon_outer_m;
  grasp_force_n_ = std::clamp(force_n, 0.0, options_.max_force_n);
  finger_speed_ = std::max(speed_mps / 2, 1e-3);
  mode_ = Mode::kGrasping;
  stalled_for_s_ = mode_time_s_ = 0;
}

void SimGripper::Stop() {
  finger_goal_ = finger_ref_ = robot_->JointPosition(finger_joint_);
  mode_ = Mode::kIdle;
}

void SimGripper::Servo(double dt) {
  mode_time_s_ += dt;
  // Stalled: the width has stayed within a band for a while (contact jitter makes the
  // instantaneous finger speed a poor signal on curved objects).
  const double width = Width();
  if (std::abs(width - stall_width_) > options_.stall_band_m) {
    stall_width_ = width;
    stalled_for_s_ = 0.0;
  } else {
    stalled_for_s_ += dt;
  }
  const bool stalled = mode_time_s_ > options_.stall_time_s && stalled_for_s_ > options_.stall_time_s;
  switch (mode_) {
    case Mode::kMoving: {
      TrackStep(finger_goal_, finger_speed_, options_.finger_acceleration_mps2, dt, &finger_ref_,
                &finger_ref_velocity_);
      robot_->SetMotor(finger_joint_, finger_ref_, finger_ref_velocity_, 0.2, 1.0, options_.move_force_n);
      const bool arrived = std::abs(robot_->JointPosition(finger_joint_) - finger_goal_) < 2.5e-4;
      if (arrived || (stalled && finger_ref_ == finger_goal_)) mode_ = Mode::kIdle;
      break;
    }
    case Mode::kIdle:
      robot_->SetMotor(finger_joint_, finger_ref_, 0.0, 0.2, 1.0, options_.move_force_n);
      break;
    case Mode::kGrasping:
    case Mode::kHolding: {
      // Pure velocity control closing the fingers, its force capped at the grasp force: once
      // the pads touch, they squeeze with that force. Closed on nothing, the fingers are held
      // just off their lower limit instead: Bullet's one-sided limit rows, fighting a motor
      // and the finger gear at once, let the fingers through (seen at 40 N).
      const double lower = robot_->description().joints[finger_joint_].lower;
      if (robot_->JointPosition(finger_joint_) < lower + 5e-4)
        robot_->SetMotor(finger_joint_, lower + 2e-4, 0.0, 0.2, 1.0, grasp_force_n_);
      else
        robot_->SetMotor(finger_joint_, 0.0, -finger_speed_, 0.0, 1.0, grasp_force_n_);
      if (mode_ == Mode::kGrasping && stalled) mode_ = Mode::kHolding;
      finger_ref_ = robot_->JointPosition(finger_joint_);
      break;
    }
  }
}

}  // namespace tts::robots
