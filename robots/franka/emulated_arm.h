#pragma once
// What the FCI emulator moves: a simulated Panda (the Bullet world's, behind its sim backend)
// seen as a robot's joint servo. Implemented where the world is (the harness, tests); the
// emulator only calls these from its 1 kHz thread.

#include "robots/robot_backend.h"

namespace tts::robots {

class EmulatedArm {
 public:
  virtual ~EmulatedArm() = default;
  // The measured state (q, dq, base_T_tcp of the TCP the controllers use).
  virtual RobotState Read() = 0;
  // The joint position the robot's motion generator commands now (rad).
  virtual void Command(const Vector7d& q) = 0;
  // Lets dt seconds of simulated time pass (physics steps as they fall due).
  virtual void Advance(double dt_s) = 0;
};

}  // namespace tts::robots
