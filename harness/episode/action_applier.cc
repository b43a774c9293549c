#include "harness/episode/action_applier.h"

#include <cmath>

namespace tts::episode {

ApplyResult ActionApplier::Apply(const controllers::Action& action) {
  ApplyResult result;
  result.ik_ok = backend_->CommandTcp(action.base_T_tcp_target);
  const robots::RobotState s = backend_->ReadState();
  const double wanted = action.gripper_width_m;
  if (wanted < s.gripper_width_m - options_.hysteresis_m && last_ != Gripper::kClosed) {
    backend_->GripperGrasp(std::max(wanted, 0.0), options_.grasp_speed_mps, action.grasp_force_n,
                           options_.grasp_epsilon_m, options_.grasp_epsilon_m);
    last_ = Gripper::kClosed;
    last_width_ = wanted;
    result.gripper_command = true;
    result.grasp_started = true;
  } else if (wanted > s.gripper_width_m + options_.hysteresis_m &&
             (last_ != Gripper::kOpen || std::abs(wanted - last_width_) > options_.hysteresis_m)) {
    backend_->GripperMove(wanted, options_.gripper_speed_mps);
    last_ = Gripper::kOpen;
    last_width_ = wanted;
    result.gripper_command = true;
  }
  return result;
}

void ActionApplier::Hold() { backend_->CommandJoints(backend_->ReadState().q); }

}  // namespace tts::episode
