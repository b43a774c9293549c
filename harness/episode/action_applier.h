#pragma once
// Turns the controller's Action (TCP pose + gripper width) into RobotBackend commands, the
// same on simulation and hardware. The arm target is streamed every control step; the
// gripper gets a command only when the wanted width changes side: clearly below the current
// opening starts a grasp (close with force until the pads stop, as franka::Gripper::grasp),
// clearly above starts a move. That keeps a policy that emits a width every step from
// restarting the gripper 15 times a second.

#include "controllers/controller.h"
#include "robots/robot_backend.h"

namespace tts::episode {

struct ActionApplierOptions {
  double hysteresis_m = 0.01;  // width change that counts as "clearly"
  double gripper_speed_mps = 0.1;
  double grasp_speed_mps = 0.05;
  double grasp_epsilon_m = 0.08;  // grasp() accepts any width: the policy said "close"
};

struct ApplyResult {
  bool ik_ok = true;             // false: the TCP target was unreachable, the arm kept its target
  bool gripper_command = false;  // a gripper command was started
  bool grasp_started = false;    // that command was a grasp (closing)
};

class ActionApplier {
 public:
  explicit ActionApplier(robots::RobotBackend* backend, ActionApplierOptions options = {})
      : backend_(backend), options_(options) {}
  ApplyResult Apply(const controllers::Action& action);
  // Holds the arm where it is (during modelled compute time).
  void Hold();

 private:
  robots::RobotBackend* backend_;
  ActionApplierOptions options_;
  enum class Gripper { kNone, kOpen, kClosed } last_ = Gripper::kNone;
  double last_width_ = -1.0;
};

}  // namespace tts::episode
