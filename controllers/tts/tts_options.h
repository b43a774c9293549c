#pragma once
// Settings of the `tts` controller (controllers/configs/tts.yaml documents every key): the
// planning side (loop/planning_options.h, its keys at the top level), the Track Predictor and
// Action Policy checkpoints, and how the policy's action chunks become one action per step.

#include <string>

#include "common/config/fields.h"
#include "controllers/tts/loop/planning_options.h"

namespace tts::controllers::tts_loop {

struct TtsOptions {
  // The planning side. Here the cascade (LTP flags, the verifier confirms: relation failures
  // 31 -> 15 of 140, results/table1_tts_cascade_phase/), a placement waits for the release (the
  // policy's hand may hover closed over y while the relation predictor already reads the
  // placement), and a guard for 2 s of checks (the arm over a box makes the predictor read a
  // cube in it "apart" for a second).
  loop::PlanningOptions planning = [] {
    loop::PlanningOptions p;
    p.relation_mode = "cascade";
    p.placed_after_release = true;
    p.guard_confirm_checks = 6;
    return p;
  }();
  std::string policy_checkpoint = "controllers/checkpoints/policy_anchored.pt";
  std::string track_checkpoint = "controllers/checkpoints/track.pt";
  // Temporal ensembling of the overlapping chunks (ACT): the action of a step is the weighted
  // mean of every chunk's prediction for it, weight exp(-ensemble_m * i) with i = 0 the oldest.
  // Off: the newest chunk's first action.
  bool ensemble = true;
  double ensemble_m = 0.1;
  // A policy with `output: waypoint` (policy/waypoint_follower.h): the TCP's speed towards the
  // waypoint, how near it must be for a gripper change, and the weight of the newest waypoint
  // in an exponential average over steps (1: the newest alone).
  double waypoint_speed_mps = 0.15;
  double waypoint_gate_m = 0.015;
  double waypoint_smoothing = 1.0;
  // The TCP's path stepped from the last commanded position, at most this far ahead of the TCP as
  // measured (policy/waypoint_follower.h; 0: from the measured TCP each step).
  double waypoint_lead_m = 0.0;
  // Keep only the yaw of a waypoint's rotation, the gripper pointing down (the demos' grasps and
  // placements are top-down).
  bool waypoint_top_down = true;
  // A waypoint policy that keeps the TCP within stall_radius_m for stall_s is sent back to its
  // start pose (0: never).
  double stall_s = 4.0;
  double stall_radius_m = 0.01;
  // A policy with `output: anchored` (policy/anchored_waypoint.h): a waypoint against the TCP is
  // taken once, against the TCP where it was given, and held until the TCP is within
  // waypoint_gate_m of it (or the anchor changes); the next one is taken from there. Off: taken
  // again every step, against the TCP as it moves (a biased offset then never ends).
  bool latch_tcp_waypoints = true;
  // output: anchored: a grasp waypoint against x (the predicted opening closed) no higher than
  // this below x's perceived top, so that the hand closes around x rather than over it (0: off;
  // 0.02: dsb_seen 4/20 from 0/20, results/table1_tts_grasp_cap/).
  double grasp_below_top_m = 0.02;
  // output: anchored: against x with the hand open, a predicted opening below this is a grasp
  // (elsewhere the follower's 0.04 m). The demos' openings are 0.08 or 0; regressed, the opening
  // over x came out between (dsb_seen seed 1000: 0.042 m, the hand hovering 2 cm over the brown
  // weight for 100 s, sent back by the stall recovery nine times).
  double grasp_close_below_m = 0.05;
  // ... and against y holding x, a predicted opening above this is a release, made where the TCP
  // is once it is over the waypoint (xy) and no higher than it (the policy's opening over a box
  // stayed at 0-3.5 cm while it pressed the cube down, dpp_seen seed 5103). 0: off.
  double release_open_above_m = 0.025;
  // output: anchored: the gripper closes only at a waypoint against x and opens only at one
  // against x or y; against the TCP it stays as it is. In the demos a grasp is at x and a release
  // at y; a closing against the TCP is the lift after a grasp predicted with an empty hand.
  bool grip_at_anchors = true;
  // output: anchored: the anchors the policy may pick follow the hand's phase, as in the demos'
  // labels: the TCP only within phase_near_m (xy) of where the gripper last closed or opened
  // (the lift after a grasp, the retreat after a release); x unless holding (closed with the
  // measured opening at least phase_empty_below_m); y while holding, or with the hand open within
  // phase_near_m of y's perceived top (just released). None allowed and perceived: no mask.
  // Closed on nothing (a missed or lost grasp) the hand opens. policy/phase_mask.h; with
  // grip_at_anchors, on the seen settings' first 6 seeds: grasps closed more than 4 cm (xy) from
  // any object 26 of 47 -> 2 of 28, stalls 62 -> 30, successes 5/18 either way.
  bool phase_mask = true;
  double phase_near_m = 0.06;
  double phase_empty_below_m = 0.005;
  // ... and the TCP for one waypoint after a gripper change only. Tried, not the default:
  // results/table1_tts_phase_once/ (a policy holding x no longer hovers against the TCP, ss_unseen
  // 8 -> 12 of 20, but ss_seen 12 -> 8 and dpp_unseen 10 -> 5).
  bool phase_one_tcp_waypoint = false;
  // ... or only while holding x: one waypoint after the grasp (the lift), then on to y; after a
  // release as phase_mask alone. Holding the weight after its lift, the retrained policy
  // (y_estimate: third_person) switched between the TCP and y, or stayed against the TCP, to the
  // time limit (development seeds dsb_seen 1106, dsb_perturbed 2100 and 2103).
  bool phase_one_lift = true;
  // ... and closed on nothing, the hand opens where it is, not at the next waypoint: a missed
  // grasp, or x taken out of the hand (dpp_perturbed), left the fingers closed, and the closed
  // hand was led low across the table to x's waypoint, pushing x ahead of it (development seeds
  // dpp_perturbed 71xx; evaluation seed 7006, where it was seen, pushed the cube off the table).
  bool open_empty_here = true;
  // output: anchored: a waypoint against x (the hand open) or y (holding) approached from above
  // (policy/approach.h): more than approach_within_m (xy) from it, the TCP first rises to the
  // anchor's perceived top + approach_clear_m and moves across at that height; the gripper
  // changes only in the descent. 0: off.
  // output: anchored: a waypoint against an x whose perceived top is elongated (its long side's
  // strength, perception/object_estimate.h, at least this) turned so that the pads close across
  // it (dpp's bitter melon and corn: 14 and 13.4 cm long, the hand opens 8 cm). 0: off.
  double grasp_across_long_above = 0.4;
  // output: anchored: while holding x, y's perceived top is remembered from where the TCP was
  // farther than this (xy) from it and used when nearer: over y, x and the hand hide part of it
  // (dsb_seen seed 1000: the right pan's top jumped 6 cm from step to step with the weight over
  // it, and the release never came). 0: off, the default since y's estimate comes from the
  // third-person view (policy_anchored.yaml, y_estimate): that is steady close over y (7 mm from
  // the pan's centre, median, in the DSB demos), remembered from 20 cm it was often the worst
  // (the arm carrying x then hides the pan's near side: dsb_seen 1106, 4 cm off), and the
  // network's offsets were learnt against the estimate of the step itself.
  double y_remember_near_m = 0.0;
  // output: anchored: holding x, a waypoint against y moves along y's long centre line to the
  // point farthest (up to this, m) from the objects perceived in y, nearest y's centre among
  // equals (policy/release_spot.h): the first two weights side by side along the beam filled
  // the pan's 8 cm and the third fell off (development seeds dsb_perturbed 2100, 2103, 2104,
  // 2106). Nothing perceived in y, or y's top not elongated (a square box): the policy's
  // waypoint stands. Development split: 55 -> 59 of 70 (without the elongation gate 55 -> 45,
  // cubes released beside dpp's boxes). 0: off.
  double release_clear_m = 0.05;
  double approach_within_m = 0.02;
  double approach_clear_m = 0.06;
  // The subgoal's y, or x while not held, perceived in neither view for look_again_s: back to
  // the start pose, the arm out of the third-person view, and held there until it is perceived
  // again (0: never). A held x hidden by the fingers is not lost.
  double look_again_s = 1.0;
  // ... and, while it stays unseen, the start pose this far (m) to the left and to the right in
  // turn, each held look_again_s (the start pose itself hid a snatched cube under the arm in
  // dpp_perturbed seed 7101, a development seed). 0: the start pose only.
  double look_scan_m = 0.18;
};

// Reads and checks the settings. Throws config::ConfigError naming the source and the key.
TtsOptions ReadTtsOptions(const config::ConfigNode& node);

template <class V>
void DescribeFields(TtsOptions& o, V& v) {
  loop::DescribePlanningFields(o.planning, v);
  v("policy_checkpoint", o.policy_checkpoint);
  v("track_checkpoint", o.track_checkpoint);
  v("ensemble", o.ensemble);
  v("ensemble_m", o.ensemble_m);
  v("waypoint_speed_mps", o.waypoint_speed_mps);
  v("waypoint_gate_m", o.waypoint_gate_m);
  v("waypoint_smoothing", o.waypoint_smoothing);
  v("waypoint_lead_m", o.waypoint_lead_m);
  v("waypoint_top_down", o.waypoint_top_down);
  v("stall_s", o.stall_s);
  v("stall_radius_m", o.stall_radius_m);
  v("latch_tcp_waypoints", o.latch_tcp_waypoints);
  v("grasp_below_top_m", o.grasp_below_top_m);
  v("grasp_close_below_m", o.grasp_close_below_m);
  v("release_open_above_m", o.release_open_above_m);
  v("grip_at_anchors", o.grip_at_anchors);
  v("phase_mask", o.phase_mask);
  v("phase_near_m", o.phase_near_m);
  v("phase_empty_below_m", o.phase_empty_below_m);
  v("phase_one_tcp_waypoint", o.phase_one_tcp_waypoint);
  v("phase_one_lift", o.phase_one_lift);
  v("open_empty_here", o.open_empty_here);
  v("grasp_across_long_above", o.grasp_across_long_above);
  v("y_remember_near_m", o.y_remember_near_m);
  v("release_clear_m", o.release_clear_m);
  v("approach_within_m", o.approach_within_m);
  v("approach_clear_m", o.approach_clear_m);
  v("look_again_s", o.look_again_s);
  v("look_scan_m", o.look_scan_m);
}

}  // namespace tts::controllers::tts_loop
