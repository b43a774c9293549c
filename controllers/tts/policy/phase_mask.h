#pragma once
// Which anchors an anchored policy (policy/anchored_waypoint.h) may pick, from the hand's phase
// (issue 13; tts.yaml phase_mask, grip_at_anchors). The demos' labels have a structure the
// network does not always keep running: a grasp is at x, the lift after it against the TCP, the
// carry and the release at y, the retreat after it against the TCP; x is never an anchor while
// held. Run without it, the policy moved away from x over it with the hand open as if lifting
// (dsb_seen seed 1001), and closed against the TCP with an empty hand (334 of 540 grasps in
// results/table1_tts_grasp_cap/ closed more than 4 cm from any object).
// Reads proprioception, the perceived anchors and the follower's gripper state only.

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "controllers/tts/policy/anchored_waypoint.h"

namespace tts::policy {

struct PhaseMaskOptions {
  double near_m = 0.06;          // "near" (xy): the last gripper change, y's top
  double empty_below_m = 0.005;  // closed with the measured opening below this: holding nothing
  bool one_tcp_waypoint = false; // the TCP for one waypoint after a gripper change only
  bool one_lift = false;         // ... after a grasp only, while holding (the lift)
};

struct HandPhase {
  bool closed = false;      // the follower's commanded state
  double opening_m = 0.08;  // measured
  Eigen::Vector2d tcp_xy = Eigen::Vector2d::Zero();
  std::optional<Eigen::Vector2d> last_change_xy;  // the TCP when the gripper last closed or opened
  int tcp_waypoints_since_change = 0;              // waypoints against the TCP reached since then
};

// Closed with the measured opening below empty_below_m: the grasp missed or x slipped out.
bool HoldingNothing(const HandPhase& hand, const PhaseMaskOptions& options);
// Closed on something: the measured opening at least empty_below_m.
bool Holding(const HandPhase& hand, const PhaseMaskOptions& options);

// Per anchor (TCP, x, y): the TCP only near the last gripper change (the demos' lift or
// retreat; with one_tcp_waypoint, for one waypoint after it); x unless holding; y while
// holding, or with the hand open near y's perceived top (just released); with one_lift, holding
// x, for one waypoint after the grasp (then on to y). Holding nothing, the
// controller opens the hand (the demos never show a closed empty hand: the policy, asked there,
// stayed over x closed).
std::vector<bool> PhaseAnchors(const Anchors& anchors, const HandPhase& hand, const PhaseMaskOptions& options);

// Closed on nothing: `next` becomes the TCP's position (tcp) with the hand open, so that the
// follower (which changes the opening only at its waypoint) opens it here and now. A missed
// grasp or x taken out of the hand (dpp_perturbed) left the fingers closed; led on to x's
// waypoint, the closed hand pushed x ahead of it, low across the table. Returns whether it did.
bool OpenEmptyHandHere(const HandPhase& hand, const PhaseMaskOptions& options, const Eigen::Vector3d& tcp,
                       double open_width_m, PolicyAction* next);

// An opening change the anchor does not allow undone: the gripper closes only against x and
// opens only against x or y; against the TCP it stays as it is. `open_width_m` is what an open
// command reads.
void KeepGripUnlessAtAnchor(int anchor, bool closed, double close_below_m, double open_width_m, PolicyAction* action);

}  // namespace tts::policy
