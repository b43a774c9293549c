#pragma once
// RobotBackend of a real Franka Panda (or the FCI emulator) through libfranka: one
// franka::Robot::control loop with the joint-position motion generator runs at 1 kHz on its
// own thread from construction to destruction; each tick moves a JointLimiter (velocity,
// acceleration and jerk limits of the Panda) toward the latest joint goal, so the controller's
// 15 Hz targets reach libfranka without a discontinuity. TCP targets are solved by the Panda's
// inverse kinematics seeded from the last goal, as in simulation. A libfranka exception
// (reflex, communication error) ends the loop; error() says why and the arm is then not
// commanded any more, unless automatic_error_recovery is set, which calls
// automaticErrorRecovery() once and restarts the loop.
//
// NOT IMPLEMENTED: the gripper (franka::Gripper on a worker thread): the Gripper* calls throw
// std::logic_error; impedance settings from config.

#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "robots/kinematics/inverse_kinematics.h"
#include "robots/robot_backend.h"
#include "robots/safety/joint_limiter.h"
#include "robots/safety/safety_limits.h"

namespace franka {
class Robot;
}

namespace tts::robots {

struct FrankaBackendOptions {
  std::string robot_ip = "127.0.0.1";
  // libfranka refuses to run without a real-time kernel unless this is false.
  bool enforce_realtime = true;
  // libfranka's own rate limiter and low-pass filter over our (already limited) commands. On a
  // machine without a real-time kernel they start from a stale q_d whenever a state is answered
  // late and then cause the discontinuities they should prevent: off for the emulator.
  bool libfranka_rate_limit = true;
  double libfranka_cutoff_hz = 100.0;
  bool automatic_error_recovery = false;
};

class FrankaBackend final : public RobotBackend {
 public:
  // Connects (throws franka::Exception's message as std::runtime_error if it cannot) and starts
  // the control loop holding the arm where it is.
  FrankaBackend(const FrankaBackendOptions& options, InverseKinematics ik, const SafetyLimits& limits);
  ~FrankaBackend() override;  // brings the arm to rest and ends the motion

  RobotState ReadState() const override;
  void CommandJoints(const Vector7d& q_target) override;
  bool CommandTcp(const Eigen::Isometry3d& base_T_tcp_target) override;
  void GripperMove(double width_m, double speed_mps) override;
  void GripperGrasp(double width_m, double speed_mps, double force_n, double epsilon_inner_m,
                    double epsilon_outer_m) override;
  void GripperStop() override;

  // Empty while the loop runs; otherwise libfranka's exception message.
  std::string error() const;
  bool running() const { return running_.load(); }
  // True once the reference has come to rest at the current goal.
  bool Settled() const;

 private:
  void ControlLoop();

  FrankaBackendOptions options_;
  InverseKinematics ik_;
  Vector7d lower_, upper_;
  std::unique_ptr<franka::Robot> robot_;
  mutable std::mutex mutex_;  // guards everything below
  JointLimiter limiter_;
  Vector7d goal_ = Vector7d::Zero();
  RobotState state_;
  bool started_ = false;
  bool finish_ = false;
  std::string error_;
  std::atomic<bool> running_{false};
  std::thread thread_;
};

}  // namespace tts::robots
