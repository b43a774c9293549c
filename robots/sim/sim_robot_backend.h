#pragma once
// RobotBackend of a Panda simulated as a BulletRobot. Servo(dt) runs once per physics step
// (the world's pre-step hook): a per-joint trajectory that respects velocity and
// acceleration limits moves the joint motors toward the latest target; the gripper runs
// its move/grasp state machine on the finger motor (the second finger follows by a gear).

#include <memory>
#include <string>

#include "robots/bullet/bullet_robot.h"
#include "robots/kinematics/inverse_kinematics.h"
#include "robots/robot_backend.h"

namespace tts::robots {

struct SimBackendOptions {
  std::string base_link = "panda_link0";
  std::string tcp_link = "panda_tcp";
  std::string finger_joint = "panda_finger_joint1";  // the leader; its value is half the width
  // Joint acceleration limits (rad/s²), Panda's; velocity limits come from the URDF.
  Vector7d max_acceleration = (Vector7d() << 15, 7.5, 10, 12.5, 15, 20, 20).finished();
  double velocity_scale = 1.0;  // fraction of the limits the trajectory uses
  double acceleration_scale = 1.0;
  double arm_kp = 0.2;  // Bullet motor gains
  double arm_kd = 1.0;
  double gripper_move_force_n = 20.0;
  double finger_acceleration_mps2 = 1.0;  // of each finger's trajectory in move()
  double gripper_max_force_n = 70.0;  // Franka Hand continuous force; grasp() clamps to it
  // A gripper operation ends when the width has stayed within this band for
  // `finger_stall_time_s` (and the operation has run at least that long).
  double finger_stall_band_m = 5e-4;
  double finger_stall_time_s = 0.15;
  IkOptions ik;
};

class SimRobotBackend final : public RobotBackend {
 public:
  SimRobotBackend(BulletRobot* robot, const SimBackendOptions& options = {});

  RobotState ReadState() const override;
  void CommandJoints(const Vector7d& q_target) override;
  bool CommandTcp(const Eigen::Isometry3d& base_T_tcp_target) override;
  void GripperMove(double width_m, double speed_mps) override;
  void GripperGrasp(double width_m, double speed_mps, double force_n, double epsilon_inner_m,
                    double epsilon_outer_m) override;
  void GripperStop() override;

  // Puts the arm and fingers at rest at these values outside the dynamics, targets too.
  void Reset(const Vector7d& q, double gripper_width_m);
  // One servo tick of length dt (s); call before every physics step.
  void Servo(double dt_s);

  const InverseKinematics& ik() const { return ik_; }
  double time_s() const { return time_s_; }

 private:
  enum class GripperMode { kIdle, kMoving, kGrasping, kHolding };

  void ServoArm(double dt);
  void ServoGripper(double dt);
  double Width() const;

  BulletRobot* robot_;
  SimBackendOptions options_;
  InverseKinematics ik_;
  int arm_joint_[7];
  int finger_joint_ = -1;
  int finger_follower_ = -1;
  Vector7d lower_, upper_, max_velocity_;
  Vector7d q_goal_ = Vector7d::Zero();
  Vector7d q_ref_ = Vector7d::Zero();
  Vector7d dq_ref_ = Vector7d::Zero();
  double time_s_ = 0.0;

  GripperMode gripper_mode_ = GripperMode::kIdle;
  double finger_goal_ = 0.0;      // per finger, m
  double finger_ref_ = 0.0;       // per finger, m
  double finger_ref_velocity_ = 0.0;
  double finger_speed_ = 0.05;    // per finger, m/s
  double grasp_force_n_ = 0.0;
  double grasp_width_ = 0.0, eps_inner_ = 0.0, eps_outer_ = 0.0;
  double stalled_for_s_ = 0.0, mode_time_s_ = 0.0, stall_width_ = 0.0;
};

}  // namespace tts::robots
