#pragma once
// Test helper: the simulated Panda of a ServoedWorld as the FCI emulator's arm; the physics
// steps as the emulator's 1 kHz clock makes them due; objects can be put on its table.

#include <mutex>

#include "robots/franka/emulated_arm.h"
#include "tests/support/servoed_world.h"

namespace tts::testing {

class EmulatedSimArm final : public robots::EmulatedArm {
 public:
  robots::RobotState Read() override {
    std::lock_guard<std::mutex> lock(mutex_);
    return rig_.backend.ReadState();
  }
  void Command(const robots::Vector7d& q) override {
    std::lock_guard<std::mutex> lock(mutex_);
    rig_.backend.CommandJoints(q);
  }
  void GripperMove(double width_m, double speed_mps) override {
    std::lock_guard<std::mutex> lock(mutex_);
    rig_.backend.GripperMove(width_m, speed_mps);
  }
  void GripperGrasp(double width_m, double speed_mps, double force_n, double epsilon_inner_m,
                    double epsilon_outer_m) override {
    std::lock_guard<std::mutex> lock(mutex_);
    rig_.backend.GripperGrasp(width_m, speed_mps, force_n, epsilon_inner_m, epsilon_outer_m);
  }
  void GripperStop() override {
    std::lock_guard<std::mutex> lock(mutex_);
    rig_.backend.GripperStop();
  }
  void Advance(double dt_s) override {
    std::lock_guard<std::mutex> lock(mutex_);
    due_s_ += dt_s;
    const double step = rig_.world.config().physics.time_step_s;
    while (due_s_ >= step) {
      rig_.world.Step();
      due_s_ -= step;
    }
  }
  void Reset(const robots::Vector7d& q) {
    std::lock_guard<std::mutex> lock(mutex_);
    rig_.backend.Reset(q, 0.08);
  }
  // An object on the table (before a client moves the arm); its position in the world (m).
  int AddObject(const world::ObjectSpec& spec) {
    std::lock_guard<std::mutex> lock(mutex_);
    return rig_.world.AddObject(spec);
  }
  Eigen::Vector3d ObjectPosition(int object) {
    std::lock_guard<std::mutex> lock(mutex_);
    return rig_.world.ObjectPose(object).translation();
  }

 private:
  std::mutex mutex_;
  ServoedWorld rig_;
  double due_s_ = 0.0;
};

}  // namespace tts::testing
