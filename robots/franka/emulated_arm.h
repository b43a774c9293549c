#pragma once
// What the FCI emulator moves: a simulated Panda with its Franka Hand (the Bullet world's,
// behind its sim backend) seen as a robot's joint servo and gripper. Implemented where the
// world is (the harness, tests); the emulator calls these from its 1 kHz thread and its
// gripper service, so an implementation guards its world with a mutex.

#include "robots/robot_backend.h"

namespace tts::robots {

class EmulatedArm {
 public:
  virtual ~EmulatedArm() = default;
  // The measured state (q, dq, base_T_tcp of the TCP the controllers use; the gripper's width,
  // busy and grasp_detected).
  virtual RobotState Read() = 0;
  // The joint position the robot's motion generator commands now (rad).
  virtual void Command(const Vector7d& q) = 0;
  // Lets dt seconds of simulated time pass (physics steps as they fall due).
  virtual void Advance(double dt_s) = 0;
  // The gripper's operations, as RobotBackend's (started here, finished by the physics).
  virtual void GripperMove(double width_m, double speed_mps) = 0;
  virtual void GripperGrasp(double width_m, double speed_mps, double force_n, double epsilon_inner_m,
                            double epsilon_outer_m) = 0;
  virtual void GripperStop() = 0;
};

}  // namespace tts::robots
