#pragma once
// Collision-free joint-space paths for the 7 arm joints: OMPL's RRTConnect in a
// RealVectorStateSpace(7) bounded by the joint limits, validity from a caller's predicate
// (the expert passes GroundTruth::ArmCollisionFree), then shortcutting and B-spline smoothing
// with fixed iteration counts. Everything here is deterministic for a given seed: the planner
// stops on an iteration budget (the wall-clock limit is only a safety net that a normal query
// never reaches), and OMPL's global seed is set from `seed` before each query.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "robots/robot_backend.h"

namespace tts::controllers::expert {

using robots::Vector7d;

struct PlannerOptions {
  // Joint bounds kept this far inside the limits (rad).
  double limit_margin_rad = 0.02;
  // Edge checking resolution, as a fraction of the space's extent (~13 rad for the Panda):
  // 0.0015 checks every ~0.02 rad.
  double check_resolution = 0.0015;
  double range_rad = 0.5;             // RRTConnect's step
  int max_iterations = 20000;         // planner budget
  double safety_time_limit_s = 20.0;  // wall-clock net, never the normal stop
  int shortcut_steps = 200;
  int smoothing_steps = 3;
};

enum class PlanStatus { kSolved, kInvalidStart, kInvalidGoal, kNoPath };
std::string ToString(PlanStatus status);

struct JointPath {
  PlanStatus status = PlanStatus::kNoPath;
  std::vector<Vector7d> waypoints;  // start ... goal, every edge collision-free
  int iterations = 0;
  bool ok() const { return status == PlanStatus::kSolved; }
};

using StateValidity = std::function<bool(const Vector7d& q)>;

// A path from `start` to `goal` within [lower, upper] through valid states.
JointPath PlanJointPath(const Vector7d& start, const Vector7d& goal, const Vector7d& lower, const Vector7d& upper,
                        const StateValidity& valid, std::uint64_t seed, const PlannerOptions& options = {});

// Whether the straight segment a -> b is valid at the planner's resolution (rad).
bool SegmentValid(const Vector7d& a, const Vector7d& b, const StateValidity& valid, double step_rad = 0.02);

}  // namespace tts::controllers::expert
