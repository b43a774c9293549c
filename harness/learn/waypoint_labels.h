#pragma once
// Waypoint labels of a robot demo (issue 13; the Action Policy's `output: waypoint`): where the
// expert's commanded motion heads next. The expert streams a move's TCP targets one per step,
// holds the last until the arm has arrived, and changes the opening only while the arm holds
// (controllers/expert/primitive_executor.h). A waypoint is a frame where
//  - a hold starts: the commanded pose is the one of the frame before, and that one had moved
//    (the end of a move: over x, at x, lifted, over y, ...), or
//  - the commanded opening changes (a grasp or a release, at the pose held).
// Frame t's label is the commanded action at the first waypoint after t: a frame during a move
// is labelled with the move's end, a frame of a hold with what follows it. Read from the
// commanded actions only (with DART demos the clean targets), never from the simulator state.

#include <vector>

#include "harness/dataset/dataset_types.h"

namespace tts::learn {

struct WaypointThresholds {
  double still_m = 2e-4;      // a commanded position that moved less than this did not move
  double still_rad = 2e-3;    // and the same for its rotation
  double opening_m = 1e-4;    // an opening command that changed by more than this changed
};

// The waypoint frames of a demo's commanded actions, ascending.
std::vector<int> WaypointFrames(const std::vector<dataset::Action>& actions, const WaypointThresholds& t = {});

// Per waypoint frame, whether the gripper acts there: the opening changes at it, or it is the
// pose held right before such a change (the bottom of a descent, before the grasp).
std::vector<bool> GripWaypoints(const std::vector<dataset::Action>& actions, const std::vector<int>& waypoint_frames,
                                const WaypointThresholds& t = {});

// Per frame, the first waypoint frame after it; the last frame for frames after the last
// waypoint (the final hold).
std::vector<int> NextWaypointPerFrame(const std::vector<int>& waypoint_frames, int num_frames);

}  // namespace tts::learn
