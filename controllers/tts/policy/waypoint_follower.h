#pragma once
// How the `tts` controller turns the Action Policy's waypoints (`output: waypoint`: the pose and
// opening the demo's motion heads for next) into one action per control step:
//  - the TCP target steps towards the waypoint at a bounded speed (position and rotation), from
//    the TCP as measured;
//  - the gripper closes (or opens) only when the policy asks for it with the TCP near the
//    waypoint: in the demos an opening changes at the pose held, never on the way;
//  - after a gripper command the arm holds until the measured opening has stopped changing, as
//    the expert's gripper primitive waits (a Franka Hand grasp is a blocking call too).
// Reads only proprioception and the policy's output.

#include <optional>

#include <Eigen/Geometry>

#include "controllers/controller.h"
#include "controllers/tts/policy/policy_input.h"

namespace tts::policy {

struct WaypointFollowerOptions {
  double control_period_s = 1.0 / 15;
  double max_speed_mps = 0.15;      // the expert's moves run at 0.1-0.2 m/s
  double max_turn_rps = 1.5;
  double gripper_gate_m = 0.015;    // the TCP this near the waypoint for an opening change
  double close_below_m = 0.04;      // a predicted opening below this means closed
  double open_width_m = 0.08;
  double gripper_still_mps = 0.004; // the opening changing slower than this has finished
  double gripper_wait_max_s = 2.0;
  // The path is stepped from the last commanded position, at most this far ahead of the TCP as
  // measured (0: from the measured TCP each step, whose tracking lag then adds up).
  double lead_m = 0.0;
};

class WaypointFollower {
 public:
  explicit WaypointFollower(WaypointFollowerOptions options = {}) : options_(options) {}

  // The commanded opening starts from the measured one.
  void Reset(const robots::RobotState& robot);
  // The action of this step towards `waypoint`.
  controllers::Action Step(const PolicyAction& waypoint, const robots::RobotState& robot);

  bool closed() const { return closed_; }
  // The opening to ask for to keep the gripper as it is (closed: 0, open: open_width_m).
  double held_opening() const { return closed_ ? 0.0 : options_.open_width_m; }
  const WaypointFollowerOptions& options() const { return options_; }
  bool waiting_for_gripper() const { return waiting_; }

 private:
  WaypointFollowerOptions options_;
  bool closed_ = false;
  bool waiting_ = false;
  double waited_s_ = 0;
  double last_width_m_ = 0;
  int still_steps_ = 0;
  Eigen::Isometry3d hold_ = Eigen::Isometry3d::Identity();
  std::optional<Eigen::Vector3d> commanded_;  // lead_m: the last commanded position
};

}  // namespace tts::policy
