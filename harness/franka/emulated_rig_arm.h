#pragma once
// The simulated Panda of a scene's SimRig as the FCI emulator's arm (robots/franka/
// emulated_arm.h): commands go to the sim backend's joint servo, physics steps as the
// emulator's 1 kHz clock makes them due (every 1/240 s of it).

#include <cstdio>
#include <memory>
#include <mutex>
#include <string>

#include "harness/rig/sim_rig.h"
#include "robots/franka/emulated_arm.h"

namespace tts::franka_emulator {

class EmulatedRigArm final : public robots::EmulatedArm {
 public:
  explicit EmulatedRigArm(const world::SceneConfig& scene) : rig_(scene, 64, 64) {}

  robots::RobotState Read() override {
    std::lock_guard<std::mutex> lock(mutex_);
    return rig_.backend().ReadState();
  }
  void Command(const robots::Vector7d& q) override {
    std::lock_guard<std::mutex> lock(mutex_);
    rig_.backend().CommandJoints(q);
  }
  void GripperMove(double width_m, double speed_mps) override {
    std::lock_guard<std::mutex> lock(mutex_);
    rig_.backend().GripperMove(width_m, speed_mps);
  }
  void GripperGrasp(double width_m, double speed_mps, double force_n, double epsilon_inner_m,
                    double epsilon_outer_m) override {
    std::lock_guard<std::mutex> lock(mutex_);
    rig_.backend().GripperGrasp(width_m, speed_mps, force_n, epsilon_inner_m, epsilon_outer_m);
  }
  void GripperStop() override {
    std::lock_guard<std::mutex> lock(mutex_);
    rig_.backend().GripperStop();
  }
  void Advance(double dt_s) override {
    std::lock_guard<std::mutex> lock(mutex_);
    due_s_ += dt_s;
    const double step = rig_.world().config().physics.time_step_s;
    while (due_s_ >= step) {
      rig_.world().Step();
      due_s_ -= step;
    }
  }

  // "name x y z" (world frame, m) of every object on the scene, one a line: what an emulator
  // run did to the scene (a rehearsal's only ground truth, printed by tts franka-emulator).
  std::string ObjectsReport() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::string out;
    for (int i = 0; i < rig_.world().num_objects(); ++i) {
      if (rig_.world().ObjectRemoved(i)) continue;
      const Eigen::Vector3d p = rig_.world().ObjectPose(i).translation();
      char line[256];
      std::snprintf(line, sizeof(line), "%s %.4f %.4f %.4f\n", rig_.world().object_spec(i).name.c_str(), p.x(), p.y(),
                    p.z());
      out += line;
    }
    return out;
  }

 private:
  std::mutex mutex_;
  rig::SimRig rig_;
  double due_s_ = 0.0;
};

}  // namespace tts::franka_emulator
