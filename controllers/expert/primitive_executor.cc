#include "controllers/expert/primitive_executor.h"

#include <cmath>

namespace tts::controllers::expert {

Primitive Primitive::Move(std::string name, std::vector<Eigen::Isometry3d> targets) {
  Primitive p;
  p.kind = Kind::kMove;
  p.name = std::move(name);
  p.tcp_targets = std::move(targets);
  p.timeout_s = 2.0;
  return p;
}

Primitive Primitive::Gripper(std::string name, double width_m, double force_n, double hold_s) {
  Primitive p;
  p.kind = Kind::kGripper;
  p.name = std::move(name);
  p.gripper_width_m = width_m;
  p.grasp_force_n = force_n;
  p.duration_s = hold_s;
  p.timeout_s = 3.0;
  return p;
}

Primitive Primitive::Wait(std::string name, double seconds) {
  Primitive p;
  p.kind = Kind::kWait;
  p.name = std::move(name);
  p.duration_s = seconds;
  return p;
}

void PrimitiveExecutor::Reset(const Eigen::Isometry3d& hold, double gripper_width_m) {
  Clear();
  target_ = hold;
  width_ = gripper_width_m;
}

void PrimitiveExecutor::Push(Primitive primitive) { queue_.push_back(std::move(primitive)); }

void PrimitiveExecutor::Clear() {
  queue_.clear();
  index_ = 0;
  elapsed_s_ = 0.0;
  started_ = false;
}

bool PrimitiveExecutor::Advance(const robots::RobotState& state) {
  Primitive& p = queue_.front();
  const double dt = options_.control_period_s;
  const bool first = !started_;
  started_ = true;
  switch (p.kind) {
    case Primitive::Kind::kMove: {
      if (index_ < p.tcp_targets.size()) {
        target_ = p.tcp_targets[index_++];
        return false;
      }
      // Settle: the arm reaches the last target and comes to rest.
      elapsed_s_ += dt;
      const double position_error = (state.base_T_tcp.translation() - target_.translation()).norm();
      const double rotation_error = Eigen::AngleAxisd(state.base_T_tcp.linear().transpose() * target_.linear()).angle();
      const bool arrived = position_error < options_.settle_position_m &&
                           rotation_error < options_.settle_rotation_rad &&
                           state.dq.cwiseAbs().maxCoeff() < options_.settle_joint_speed_rps;
      return arrived || elapsed_s_ >= p.timeout_s;
    }
    case Primitive::Kind::kGripper: {
      if (first) {
        width_ = p.gripper_width_m;
        force_ = p.grasp_force_n;
        gripper_done_ = false;
        return false;
      }
      elapsed_s_ += dt;
      // The harness starts the gripper command when it applies this step's action; the
      // backend reports busy from then on, so "not busy" is only trusted a few steps later.
      if (!gripper_done_ && ((elapsed_s_ > 3 * dt && !state.gripper_busy) || elapsed_s_ >= p.timeout_s)) {
        gripper_done_ = true;
        gripper_done_at_ = elapsed_s_;
      }
      return gripper_done_ && elapsed_s_ - gripper_done_at_ >= p.duration_s - 1e-9;
    }
    case Primitive::Kind::kWait:
      elapsed_s_ += dt;
      return elapsed_s_ >= p.duration_s - 1e-9;
  }
  return true;
}

Action PrimitiveExecutor::Step(const robots::RobotState& state) {
  // Finished primitives give way to the next one within the same step, so no step is idle.
  for (int guard = 0; !queue_.empty() && guard < 64; ++guard) {
    if (!Advance(state)) break;
    queue_.pop_front();
    index_ = 0;
    elapsed_s_ = 0.0;
    started_ = false;
  }
  Action a;
  a.base_T_tcp_target = target_;
  a.gripper_width_m = width_;
  a.grasp_force_n = force_;
  return a;
}

}  // namespace tts::controllers::expert
