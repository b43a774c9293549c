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
// The gripper (a Franka Hand) is a franka::Gripper on the same address, its blocking calls on
// worker threads: one runs move/grasp (the latest command wins: a command while one runs
// stops it first, through a second thread calling stop(), as franka::Gripper allows), one
// reads the gripper's state (width, is_grasped) for ReadState(). A gripper failure (libfranka's
// CommandException) is recorded in gripper_error() and does not stop the arm; a grasp that
// closes on nothing is an outcome (grasp_detected stays false), not an error.
//
// NOT IMPLEMENTED: impedance settings from config; homing (the hand is assumed homed).

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "robots/kinematics/inverse_kinematics.h"
#include "robots/robot_backend.h"
#include "robots/safety/joint_limiter.h"
#include "robots/safety/safety_limits.h"

namespace franka {
class Robot;
class Gripper;
}  // namespace franka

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
  // Connect to the gripper service too (a Panda with its Franka Hand).
  bool gripper = true;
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
  // Empty unless a gripper command failed or the gripper's state stopped coming (libfranka's
  // message; the last one).
  std::string gripper_error() const;
  // The control_command_success_rate of the robot's states since construction: the lowest
  // seen, and the number of states read (a lost packet lowers the first below 1).
  double min_command_success_rate() const;
  uint64_t states_read() const;
  bool running() const { return running_.load(); }
  // True once the reference has come to rest at the current goal.
  bool Settled() const;

 private:
  void ControlLoop();
  struct GripperOp {
    bool grasp = false;
    double width_m = 0, speed_mps = 0, force_n = 0, epsilon_inner_m = 0, epsilon_outer_m = 0;
  };
  void StartGripper(const GripperOp& op);
  void GripperWorker();
  void GripperStopper();
  void GripperReader();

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
  double min_success_rate_ = 1.0;
  uint64_t states_read_ = 0;
  std::atomic<bool> running_{false};
  std::thread thread_;

  std::unique_ptr<franka::Gripper> gripper_;
  mutable std::mutex gripper_mutex_;  // guards everything below
  std::condition_variable gripper_cv_;
  std::optional<GripperOp> gripper_pending_;
  bool gripper_running_ = false;
  bool gripper_stop_wanted_ = false;  // the stopper is to call stop()
  bool gripper_stopping_ = false;     // the stopper's stop() is under way
  bool gripper_op_stopped_ = false;   // the running operation was stopped on purpose
  bool gripper_quit_ = false;
  double gripper_width_m_ = 0.0;
  bool gripper_grasped_ = false;
  std::string gripper_error_;
  std::thread gripper_worker_, gripper_stopper_, gripper_reader_;
};

}  // namespace tts::robots
