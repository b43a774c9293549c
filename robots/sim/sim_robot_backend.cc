#include "robots/sim/sim_robot_backend.h"

#include <algorithm>
#include <stdexcept>

#include "robots/sim/track_step.h"

namespace tts::robots {

SimRobotBackend::SimRobotBackend(BulletRobot* robot, const SimBackendOptions& options)
    : robot_(robot),
      options_(options),
      ik_(KinematicChain(robot->description(), options.base_link, options.tcp_link), options.ik),
      gripper_(robot, options.gripper) {
  const RobotDescription& d = robot_->description();
  const KinematicChain& chain = ik_.chain();
  if (chain.num_joints() != 7)
    throw std::invalid_argument(d.source + ": the sim backend drives 7 arm joints, the chain " + options.base_link +
                                " -> " + options.tcp_link + " has " + std::to_string(chain.num_joints()));
  for (int i = 0; i < 7; ++i) {
    arm_joint_[i] = d.JointIndex(chain.joint_names()[i]);
    lower_[i] = chain.lower_limits()[i];
    upper_[i] = chain.upper_limits()[i];
    max_velocity_[i] = chain.max_velocities()[i];
  }
  Reset(PandaReadyPose(), 0.08);
}

void SimRobotBackend::Reset(const Vector7d& q, double gripper_width_m) {
  for (int i = 0; i < 7; ++i) robot_->ResetJoint(arm_joint_[i], std::clamp(q[i], lower_[i], upper_[i]));
  for (int i = 0; i < 7; ++i) q_goal_[i] = robot_->JointPosition(arm_joint_[i]);
  q_ref_ = q_goal_;
  dq_ref_.setZero();
  gripper_.Reset(gripper_width_m);
}

RobotState SimRobotBackend::ReadState() const {
  RobotState s;
  s.time_s = time_s_;
  for (int i = 0; i < 7; ++i) {
    s.q[i] = robot_->JointPosition(arm_joint_[i]);
    s.dq[i] = robot_->JointVelocity(arm_joint_[i]);
  }
  s.base_T_tcp = ik_.chain().FK(s.q);
  gripper_.ReportTo(&s);
  return s;
}

void SimRobotBackend::CommandJoints(const Vector7d& q_target) { q_goal_ = q_target.cwiseMax(lower_).cwiseMin(upper_); }

bool SimRobotBackend::CommandTcp(const Eigen::Isometry3d& base_T_tcp_target) {
  // Seeded from the current goal so that successive targets stay on one IK branch.
  const IkResult r = ik_.Solve(base_T_tcp_target, Eigen::VectorXd(q_goal_), /*seed=*/0);
  if (!r.success) return false;
  q_goal_ = r.q;
  return true;
}

void SimRobotBackend::GripperMove(double width_m, double speed_mps) { gripper_.Move(width_m, speed_mps); }

void SimRobotBackend::GripperGrasp(double width_m, double speed_mps, double force_n, double epsilon_inner_m,
                                   double epsilon_outer_m) {
  gripper_.Grasp(width_m, speed_mps, force_n, epsilon_inner_m, epsilon_outer_m);
}

void SimRobotBackend::GripperStop() { gripper_.Stop(); }

void SimRobotBackend::Servo(double dt) {
  ServoArm(dt);
  gripper_.Servo(dt);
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

}  // namespace tts::robots
