#pragma once
// The robot as a controller's harness drives it, in simulation or on hardware. The shape
// follows libfranka: arm targets are streamed continuously at a fixed rate and the backend
// moves toward them within the joint limits at its own servo rate (240 Hz in simulation,
// 1 kHz on a Franka); gripper commands are franka::Gripper's (move, grasp with force, stop),
// started here and finished by the backend (blocking calls on a worker, on hardware), their
// progress and outcome read back through ReadState().

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace tts::robots {

using Vector7d = Eigen::Matrix<double, 7, 1>;

struct RobotState {
  double time_s = 0.0;
  Vector7d q = Vector7d::Zero();   // arm joints, rad
  Vector7d dq = Vector7d::Zero();  // rad/s
  Eigen::Isometry3d base_T_tcp = Eigen::Isometry3d::Identity();
  double gripper_width_m = 0.0;  // distance between the finger pads
  bool gripper_busy = false;     // a move or grasp is still running
  bool grasp_detected = false;   // as franka::GripperState::is_grasped
};

class RobotBackend {
 public:
  virtual ~RobotBackend() = default;

  virtual RobotState ReadState() const = 0;

  // Arm target in joint space (rad); clamped into the joint limits.
  virtual void CommandJoints(const Vector7d& q_target) = 0;
  // Arm target as a TCP pose in the robot base frame, solved by inverse kinematics. Returns
  // false, keeping the previous target, when no solution within the limits is found.
  virtual bool CommandTcp(const Eigen::Isometry3d& base_T_tcp_target) = 0;

  // franka::Gripper::move: open or close to a width (m) at a speed (m/s).
  virtual void GripperMove(double width_m, double speed_mps) = 0;
  // franka::Gripper::grasp: close at `speed` until the fingers stop, then hold with `force`
  // (N). grasp_detected is true while the width is within [width - eps_inner,
  // width + eps_outer].
  virtual void GripperGrasp(double width_m, double speed_mps, double force_n, double epsilon_inner_m,
                            double epsilon_outer_m) = 0;
  virtual void GripperStop() = 0;
};

}  // namespace tts::robots
