#pragma once
// A waypoint against the TCP, latched (issue 13; tts.yaml latch_tcp_waypoints): an anchored
// policy (policy/anchored_waypoint.h) gives such a waypoint as an offset from the TCP where it
// looks, so taken again every step it moves with the TCP, and an offset the network keeps
// giving (a lift it does not see ending) never ends. The latch takes it once and holds it until
// the TCP is within reached_m of it; then the next prediction is taken. The opening is always
// the newest prediction's.

#include <optional>

#include <Eigen/Core>

#include "controllers/tts/policy/policy_input.h"

namespace tts::policy {

class WaypointLatch {
 public:
  explicit WaypointLatch(double reached_m = 0.015) : reached_m_(reached_m) {}
  // The waypoint to follow this step given the newest prediction and where the TCP is.
  PolicyAction Follow(const PolicyAction& predicted, const Eigen::Vector3d& tcp);
  void Reset() { latched_.reset(); }
  bool latched() const { return latched_.has_value(); }
  // How many latched waypoints the TCP has reached since construction (Reset keeps the count).
  int reached() const { return reached_; }

 private:
  double reached_m_;
  int reached_ = 0;
  std::optional<PolicyAction> latched_;
};

}  // namespace tts::policy
