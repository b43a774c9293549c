#pragma once
// A scripted pick of one object, the first thing the harness shows a new user and what the
// grasp tests run: approach from above, descend, grasp by friction, lift, hold. It reads the
// object's true pose (privileged, like the expert) and drives the robot only through its
// RobotBackend, at the 15 Hz control rate.

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "harness/world/world.h"
#include "robots/robot_backend.h"

namespace tts::demo {

struct PickOptions {
  double approach_height_m = 0.12;  // above the grasp point
  double lift_m = 0.2;
  double hold_s = 5.0;
  double speed_mps = 0.15;  // Cartesian speed of approach and lift
  double grasp_force_n = 40.0;
  double grasp_speed_mps = 0.05;
  double control_rate_hz = 15.0;
  // Rotation of the grasp about the vertical (rad), e.g. to grasp a lying cylinder across.
  double yaw_rad = 0.0;
  // The width grasp() expects and its tolerance: what franka::Gripper::grasp takes. A
  // negative width takes the object's size across the pads (box: its y edge; sphere and
  // cylinder: the diameter).
  double expected_width_m = -1.0;
  double width_tolerance_m = 0.01;
};

struct PickPhase {
  std::string name;
  double end_time_s = 0;
  std::string detail;
};

struct PickReport {
  bool grasp_detected = false;  // what the gripper reported after closing
  bool lifted = false;          // the object rose with the hand by at least 90% of the lift
  double width_after_grasp_m = 0;
  double object_lift_m = 0;  // height gained by the object
  double slip_m = 0;         // drift of the object in the hand frame during lift and hold
  std::vector<PickPhase> phases;
};

// Runs the pick of `object` in `world` (whose pre-step hook must servo `backend`).
PickReport RunPick(world::World* world, robots::RobotBackend* backend, int object, const PickOptions& options = {});

}  // namespace tts::demo
