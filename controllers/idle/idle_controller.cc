#include "controllers/idle/idle_controller.h"

namespace tts::controllers {

ControllerSpecs IdleController::specs() const {
  ControllerSpecs s;
  s.name = "idle";
  s.needs_cameras = false;
  return s;
}

void IdleController::Reset(const EpisodeInfo&, const GroundTruth*) { has_pose_ = false; }

Action IdleController::Step(const Observation& observation, StepReport*) {
  if (!has_pose_) {
    hold_.base_T_tcp_target = observation.robot.base_T_tcp;
    hold_.gripper_width_m = observation.robot.gripper_width_m;
    has_pose_ = true;
  }
  return hold_;
}

}  // namespace tts::controllers
