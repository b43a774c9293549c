#include "controllers/tts/policy/phase_mask.h"

namespace tts::policy {

bool HoldingNothing(const HandPhase& hand, const PhaseMaskOptions& options) {
  return hand.closed && hand.opening_m < options.empty_below_m;
}

bool Holding(const HandPhase& hand, const PhaseMaskOptions& options) {
  return hand.closed && !HoldingNothing(hand, options);
}

std::vector<bool> PhaseAnchors(const Anchors& anchors, const HandPhase& hand, const PhaseMaskOptions& options) {
  const bool holding = Holding(hand, options);
  const bool near_y =
      anchors.seen[kAnchorY] && (hand.tcp_xy - anchors.position[kAnchorY].head<2>()).norm() < options.near_m;
  std::vector<bool> allowed(kNumAnchors);
  const bool once = options.one_tcp_waypoint || (options.one_lift && holding);
  allowed[kAnchorTcp] = hand.last_change_xy && (!once || hand.tcp_waypoints_since_change == 0) &&
                        (hand.tcp_xy - *hand.last_change_xy).norm() < options.near_m;
  allowed[kAnchorX] = !holding;
  allowed[kAnchorY] = holding || (!hand.closed && near_y);
  return allowed;
}

bool OpenEmptyHandHere(const HandPhase& hand, const PhaseMaskOptions& options, const Eigen::Vector3d& tcp,
                       double open_width_m, PolicyAction* next) {
  if (!HoldingNothing(hand, options)) return false;
  next->base_T_tcp_target.translation() = tcp;
  next->gripper_width_m = open_width_m;
  return true;
}

void KeepGripUnlessAtAnchor(int anchor, bool closed, double close_below_m, double open_width_m, PolicyAction* action) {
  const bool want_closed = action->gripper_width_m < close_below_m;
  if (want_closed == closed) return;
  const bool allowed = want_closed ? anchor == kAnchorX : anchor != kAnchorTcp;
  if (!allowed) action->gripper_width_m = closed ? 0.0 : open_width_m;
}

}  // namespace tts::policy
