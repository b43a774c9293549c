#include "robots/sim/human_hand_backend.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tts::robots {
namespace {

// The palm is flipped about x at zero angles: TCP z points down the base's -z.
const Eigen::Matrix3d kFlip = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();

double Nearest(double angle, double near) { return angle + 2 * M_PI * std::round((near - angle) / (2 * M_PI)); }

}  // namespace

using Vector6d = HumanHandBackend::Vector6d;

Eigen::Isometry3d HumanHandBackend::VirtualPose(const Vector6d& v) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = v.head<3>();
  t.linear() = (Eigen::AngleAxisd(v[3], Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(v[4], Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(v[5], Eigen::Vector3d::UnitX()))
                   .toRotationMatrix() *
               kFlip;
  return t;
}

Vector6d HumanHandBackend::VirtualJoints(const Eigen::Isometry3d& base_T_tcp, const Vector6d& near) {
  const Eigen::Matrix3d r = base_T_tcp.linear() * kFlip.transpose();        // Rz(yaw) Ry(pitch) Rx(roll)
  const double pitch = std::atan2(-r(2, 0), std::hypot(r(0, 0), r(1, 0)));  // in [-π/2, π/2]
  // At the gimbal lock (pitch ±π/2) only yaw ∓ roll is defined: keep the yaw.
  const double yaw = std::hypot(r(0, 0), r(1, 0)) > 1e-9 ? std::atan2(r(1, 0), r(0, 0)) : near[3];
  const Eigen::Matrix3d rest = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix().transpose() * r;
  const double roll = std::atan2(-rest(1, 2), rest(1, 1));  // Ry(pitch) Rx(roll): row 1 is (0, cos, -sin)
  // The other triple with the same rotation is (yaw + π, π - pitch, roll + π); take the nearer.
  Eigen::Vector3d a(Nearest(yaw, near[3]), Nearest(pitch, near[4]), Nearest(roll, near[5]));
  Eigen::Vector3d b(Nearest(yaw + M_PI, near[3]), Nearest(M_PI - pitch, near[4]), Nearest(roll + M_PI, near[5]));
  const Eigen::Vector3d n = near.tail<3>();
  Vector6d v;
  v.head<3>() = base_T_tcp.translation();
  v.tail<3>() = (a - n).cwiseAbs().sum() <= (b - n).cwiseAbs().sum() ? a : b;
  return v;
}

HumanHandBackend::HumanHandBackend(BulletRobot* hand, const RobotDescription& ghost_arm,
                                   const HumanHandOptions& options)
    : hand_(hand),
      options_(options),
      hand_chain_(hand->description(), options.base_link, options.tcp_link),
      ik_(KinematicChain(ghost_arm, options.ghost_base_link, options.ghost_tcp_link), options.ik),
      gripper_(hand, options.gripper) {
  const RobotDescription& d = hand_->description();
  // The closed form above must be the URDF's chain: compare them on a few configurations.
  bool matches = hand_chain_.num_joints() == 6;
  for (int k = 0; matches && k < 4; ++k) {
    Vector6d v;
    v << 0.1 * k, -0.2 + 0.07 * k, 0.3 - 0.05 * k, 0.9 * k - 1.3, 0.3 * k - 0.5, 1.1 - 0.6 * k;
    const Eigen::Isometry3d a = hand_chain_.FK(v), b = VirtualPose(v);
    matches = (a.matrix() - b.matrix()).cwiseAbs().maxCoeff() < 1e-9;
  }
  if (!matches)
    throw std::invalid_argument(d.source + ": the human hand backend needs the chain " + options.base_link + " -> " +
                                options.tcp_link +
                                " to be prismatic x, y, z then revolute z, y, x at the TCP, with the palm flipped "
                                "about x (hand.urdf)");
  for (int i = 0; i < 6; ++i) virtual_joint_[i] = d.JointIndex(hand_chain_.joint_names()[i]);
  if (ik_.chain().num_joints() != 7)
    throw std::invalid_argument(ghost_arm.source + ": the ghost arm needs 7 joints, the chain " +
                                options.ghost_base_link + " -> " + options.ghost_tcp_link + " has " +
                                std::to_string(ik_.chain().num_joints()));
  lower_ = ik_.chain().lower_limits();
  upper_ = ik_.chain().upper_limits();
  Reset(PandaReadyPose(), 0.08);
}

Vector6d HumanHandBackend::Measured() const {
  Vector6d v;
  for (int i = 0; i < 6; ++i) v[i] = hand_->JointPosition(virtual_joint_[i]);
  return v;
}

Vector6d HumanHandBackend::Reference(double t) const {
  const double s = segment_duration_s_ > 0 ? std::clamp((t - segment_start_s_) / segment_duration_s_, 0.0, 1.0) : 1.0;
  return from_ + s * (to_ - from_);
}

void HumanHandBackend::Reset(const Vector7d& q, double gripper_width_m) {
  ghost_q_ = q.cwiseMax(lower_).cwiseMin(upper_);
  const Vector6d v = VirtualJoints(ik_.chain().FK(ghost_q_), Vector6d::Zero());
  for (int i = 0; i < 6; ++i) hand_->ResetJoint(virtual_joint_[i], v[i]);
  from_ = to_ = v;
  segment_start_s_ = time_s_;
  segment_duration_s_ = 0.0;
  last_command_s_ = -1.0;
  gripper_.Reset(gripper_width_m);
}

void HumanHandBackend::SetTarget(const Eigen::Isometry3d& base_T_tcp) {
  const double now = time_s_;
  const Vector6d start = Reference(now);
  const Vector6d goal = VirtualJoints(base_T_tcp, start);
  // Due when the next target is, assuming the stream keeps its rate; a second command in the
  // same tick keeps the end time of the one it replaces.
  double period = options_.max_command_period_s;
  if (last_command_s_ >= 0 && now > last_command_s_) period = std::min(period, now - last_command_s_);
  if (last_command_s_ >= 0 && now == last_command_s_)
    period = std::max(0.0, segment_start_s_ + segment_duration_s_ - now);
  const double distance = (goal.head<3>() - start.head<3>()).norm();
  const double turn = (goal.tail<3>() - start.tail<3>()).cwiseAbs().maxCoeff();
  from_ = start;
  to_ = goal;
  segment_start_s_ = now;
  segment_duration_s_ = std::max({period, distance / options_.max_speed_mps, turn / options_.max_angular_speed_rps});
  last_command_s_ = now;
}

RobotState HumanHandBackend::ReadState() const {
  RobotState s;
  s.time_s = time_s_;
  s.q = ghost_q_;
  const Vector6d v = Measured();
  Vector6d dv;
  for (int i = 0; i < 6; ++i) dv[i] = hand_->JointVelocity(virtual_joint_[i]);
  s.base_T_tcp = VirtualPose(v);
  Matrix6Xd hand_jacobian, ghost_jacobian;
  hand_chain_.Jacobian(v, &hand_jacobian);
  ik_.chain().Jacobian(ghost_q_, &ghost_jacobian);
  const Vector6d twist = hand_jacobian * dv;
  const Eigen::Matrix<double, 6, 6> jjt =
      ghost_jacobian * ghost_jacobian.transpose() + 1e-6 * Eigen::Matrix<double, 6, 6>::Identity();
  s.dq = ghost_jacobian.transpose() * jjt.ldlt().solve(twist);
  gripper_.ReportTo(&s);
  return s;
}

void HumanHandBackend::CommandJoints(const Vector7d& q_target) {
  ghost_q_ = q_target.cwiseMax(lower_).cwiseMin(upper_);
  SetTarget(ik_.chain().FK(ghost_q_));
}

bool HumanHandBackend::CommandTcp(const Eigen::Isometry3d& base_T_tcp_target) {
  const IkResult r = ik_.Solve(base_T_tcp_target, Eigen::VectorXd(ghost_q_), /*seed=*/0);
  if (!r.success) return false;  // as the Panda would: the ghost must stay a valid arm
  ghost_q_ = r.q;
  SetTarget(base_T_tcp_target);
  return true;
}

void HumanHandBackend::GripperMove(double width_m, double speed_mps) { gripper_.Move(width_m, speed_mps); }

void HumanHandBackend::GripperGrasp(double width_m, double speed_mps, double force_n, double epsilon_inner_m,
                                    double epsilon_outer_m) {
  gripper_.Grasp(width_m, speed_mps, force_n, epsilon_inner_m, epsilon_outer_m);
}

void HumanHandBackend::GripperStop() { gripper_.Stop(); }

void HumanHandBackend::Servo(double dt) {
  // Position target: the path now; velocity feed-forward: its slope over this step. The motor
  // row drives the joint velocity to kp·(target − q)/dt + v, so the joint lands on the path.
  const Vector6d now = Reference(time_s_), next = Reference(time_s_ + dt);
  for (int i = 0; i < 6; ++i)
    hand_->SetMotor(virtual_joint_[i], now[i], (next[i] - now[i]) / dt, options_.kp, options_.kd,
                    i < 3 ? options_.max_force_n : options_.max_torque_nm);
  gripper_.Servo(dt);
  time_s_ += dt;
}

}  // namespace tts::robots
