#pragma once
// A RobotBackend simulated in a Bullet world, as the simulation rig drives it: servoed once
// before every physics step, put at rest by Reset, and with the Panda inverse kinematics its
// joints (ReadState().q) obey. Implemented by SimRobotBackend (a Panda) and HumanHandBackend
// (a free-floating hand that reports a ghost Panda's joints).

#include "robots/kinematics/inverse_kinematics.h"
#include "robots/robot_backend.h"

namespace tts::robots {

class SimBackend : public RobotBackend {
 public:
  // Puts the robot at rest at arm joints q (rad) and this gripper opening (m), outside the
  // dynamics; targets too.
  virtual void Reset(const Vector7d& q, double gripper_width_m) = 0;
  // One servo tick of length dt (s); call before every physics step.
  virtual void Servo(double dt_s) = 0;
  // The arm's inverse kinematics (panda_link0 -> panda_tcp; the base frame of ReadState).
  virtual const InverseKinematics& ik() const = 0;
};

}  // namespace tts::robots
