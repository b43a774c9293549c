#pragma once
// The simulated two-finger gripper, as franka::Gripper behaves: move(width, speed),
// grasp(width, speed, force, ε_in, ε_out) and stop(), started by the caller and finished here,
// one Servo(dt) per physics step. The leading finger's joint motor does the work; a <mimic>
// finger follows through BulletRobot's gear constraint. Grasping is by force and friction
// only (docs/physics.md). Shared by every simulated backend whose hand has such fingers (the
// Panda's Franka Hand, the human hand's finger block and thumb).

#include <string>

#include "robots/bullet/bullet_robot.h"
#include "robots/robot_backend.h"

namespace tts::robots {

struct SimGripperOptions {
  std::string finger_joint = "panda_finger_joint1";  // the leader; its value is half the width
  double move_force_n = 20.0;
  double finger_acceleration_mps2 = 1.0;  // of each finger's trajectory in move()
  double max_force_n = 70.0;              // Franka Hand continuous force; grasp() clamps to it
  // An operation ends when the width has stayed within this band for `stall_time_s` (and the
  // operation has run at least that long).
  double stall_band_m = 5e-4;
  double stall_time_s = 0.15;
};

class SimGripper final {
 public:
  // Throws std::out_of_range if the robot has no such finger joint.
  SimGripper(BulletRobot* robot, const SimGripperOptions& options = {});

  // Puts the fingers at rest at this opening (m), outside the dynamics; idle.
  void Reset(double width_m);
  void Move(double width_m, double speed_mps);
  void Grasp(double width_m, double speed_mps, double force_n, double epsilon_inner_m, double epsilon_outer_m);
  void Stop();
  // One tick of length dt (s); call before every physics step.
  void Servo(double dt_s);

  double Width() const;  // distance between the pad faces, m
  bool busy() const;     // a move or grasp is still running
  // franka::GripperState::is_grasped at this width: holding after a grasp, within its band.
  bool GraspDetected(double width_m) const;
  // Fills the gripper's fields of a backend's state: width, busy, grasp detected.
  void ReportTo(RobotState* state) const;

 private:
  enum class Mode { kIdle, kMoving, kGrasping, kHolding };

  BulletRobot* robot_;
  SimGripperOptions options_;
  int finger_joint_ = -1;
  int finger_follower_ = -1;
  Mode mode_ = Mode::kIdle;
  double finger_goal_ = 0.0;  // per finger, m
  double finger_ref_ = 0.0;   // per finger, m
  double finger_ref_velocity_ = 0.0;
  double finger_speed_ = 0.05;  // per finger, m/s
  double grasp_force_n_ = 0.0;
  double grasp_width_ = 0.0, eps_inner_ = 0.0, eps_outer_ = 0.0;
  double stalled_for_s_ = 0.0, mode_time_s_ = 0.0, stall_width_ = 0.0;
};

}  // namespace tts::robots
