#pragma once
// The safety layer: a RobotBackend in front of another one (simulated or a real Franka) that
// holds every arm command to SafetyLimits before passing it on. The same code runs in
// simulation and on hardware, so a controller meets the same limits on both.
//
// A TCP target is refused (the arm keeps its previous target) when it holds NaN/Inf, is not a
// rotation, or jumps farther than max_jump from the last accepted target; it is clipped into
// the workspace box, above the table plane, and to max_tcp_speed times the time since the last
// accepted command (at least one control period). The inverse kinematics then runs here
// (seeded from the last joint goal, as the sim backend does), the joint goal is clipped into
// the joint position margins, a solution farther from the last goal than the joint velocity
// limits allow since the last command is scaled back along the way (refused if that
// intermediate TCP is under the table or outside the box), and the backend gets a joint target. A joint target is
// checked the same way (finite, margins, at most max_velocity per elapsed time from the last goal), and refused if its
// TCP would be under the table keep-out or outside the box. The watchdog stops the arm (holds it where it is) when no
// command came for N control periods. The state monitor stops it when the measured joints leave their limits or move
// faster than their velocity limits. Every clip, refusal and stop is a SafetyEvent, for the trace.
//
// Joint acceleration and jerk are the servo loop's to hold (joint_limiter.h at 1 kHz on a
// Franka; the sim backend's velocity- and acceleration-limited trajectory at 240 Hz).

#include <string>
#include <vector>

#include "robots/kinematics/inverse_kinematics.h"
#include "robots/robot_backend.h"
#include "robots/safety/safety_limits.h"

namespace tts::robots {

struct SafetyEvent {
  double time_s = 0.0;  // the backend's clock
  std::string kind;     // e.g. "refused_non_finite", "clipped_table", "watchdog_stop"
  std::string detail;   // what came and what was done, in words
};

class SafeBackend final : public RobotBackend {
 public:
  // `inner` must outlive this. `ik` solves base_T_tcp targets for inner's arm.
  SafeBackend(RobotBackend* inner, InverseKinematics ik, SafetyLimits limits, double control_period_s);

  RobotState ReadState() const override { return inner_->ReadState(); }
  void CommandJoints(const Vector7d& q_target) override;
  bool CommandTcp(const Eigen::Isometry3d& base_T_tcp_target) override;
  void GripperMove(double width_m, double speed_mps) override;
  void GripperGrasp(double width_m, double speed_mps, double force_n, double epsilon_inner_m,
                    double epsilon_outer_m) override;
  void GripperStop() override;

  // Stops the arm if no command came for limits.watchdog_missed_periods control periods.
  // Call once per control period (the episode clock, or a real-time timer on hardware).
  void Watchdog();
  // Stops the arm if the measured state is outside the joint position or velocity limits.
  void CheckState();

  // Events since the last call, oldest first.
  std::vector<SafetyEvent> TakeEvents();
  const SafetyLimits& limits() const { return limits_; }
  bool stopped() const { return stopped_; }

 private:
  void Event(const std::string& kind, const std::string& detail);
  void Stop(const std::string& kind, const std::string& detail);
  // Seconds the next command may move over: since the last accepted one, at least a period.
  double Elapsed(double now_s) const;
  void SendJoints(const Vector7d& q, double now_s);

  RobotBackend* inner_;
  InverseKinematics ik_;
  SafetyLimits limits_;
  double period_s_;
  Vector7d q_goal_;             // the last joint goal sent to inner
  Eigen::Isometry3d tcp_goal_;  // its TCP pose (the reference for jumps and speed)
  double last_command_s_ = 0.0;
  bool stopped_ = false;
  std::vector<SafetyEvent> events_;
};

}  // namespace tts::robots
