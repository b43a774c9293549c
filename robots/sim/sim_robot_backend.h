#pragma once
// RobotBackend of a Panda simulated as a BulletRobot. Servo(dt) runs once per physics step
// (the world's pre-step hook): a per-joint trajectory that respects velocity and
// acceleration limits moves the joint motors toward the latest target; the gripper runs
// its move/grasp state machine (sim_gripper.h) on the finger motor (the second finger follows
// by a gear).

#include <memory>
#include <string>

#include "robots/bullet/bullet_robot.h"
#include "robots/kinematics/inverse_kinematics.h"
#include "robots/sim/sim_backend.h"
#include "robots/sim/sim_gripper.h"

namespace tts::robots {

struct SimBackendOptions {
  std::string base_link = "panda_link0";
  std::string tcp_link = "panda_tcp";
  // Joint acceleration limits (rad/s²), Panda's; velocity limits come from the URDF.
  Vector7d max_acceleration = (Vector7d() << 15, 7.5, 10, 12.5, 15, 20, 20).finished();
  double velocity_scale = 1.0;  // fraction of the limits the trajectory uses
  double acceleration_scale = 1.0;
  double arm_kp = 0.2;  // Bullet motor gains
  double arm_kd = 1.0;
  SimGripperOptions gripper;  // the Franka Hand (panda_finger_joint1 leads)
  IkOptions ik;
};

class SimRobotBackend final : public SimBackend {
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
  void Reset(const Vector7d& q, double gripper_width_m) override;
  // One servo tick of length dt (s); call before every physics step.
  void Servo(double dt_s) override;

  const InverseKinematics& ik() const override { return ik_; }
  double time_s() const { return time_s_; }

 private:
  void ServoArm(double dt);

  BulletRobot* robot_;
  SimBackendOptions options_;
  InverseKinematics ik_;
  int arm_joint_[7];
  Vector7d lower_, upper_, max_velocity_;
  Vector7d q_goal_ = Vector7d::Zero();
  Vector7d q_ref_ = Vector7d::Zero();
  Vector7d dq_ref_ = Vector7d::Zero();
  double time_s_ = 0.0;
  SimGripper gripper_;
};

}  // namespace tts::robots
