#include "controllers/tts/policy/waypoint_latch.h"

namespace tts::policy {

PolicyAction WaypointLatch::Follow(const PolicyAction& predicted, const Eigen::Vector3d& tcp) {
  if (latched_ && (tcp - latched_->base_T_tcp_target.translation()).norm() < reached_m_) {
    ++reached_;
    latched_.reset();
  }
  if (!latched_) latched_ = predicted;
  PolicyAction w = *latched_;
  w.gripper_width_m = predicted.gripper_width_m;
  return w;
}

}  // namespace tts::policy
