#pragma once
// What the harness writes to the trace when a grasp starts: where the TCP was against the
// nearest free object, measured in the simulator (ground truth, for the evaluator and the
// failure taxonomy only; no controller sees it).

#include <nlohmann/json.hpp>

#include "harness/world/world.h"

namespace tts::episode {

// The fields of a "grasp_start" trace line: the nearest object that can move (name), the
// TCP's offset from its centre in the TCP frame (mm; y is the fingers' closing axis, z points
// to the fingertips), the hand's yaw against the object's sides (deg, folded into [-45, 45]:
// a box's sides repeat every quarter turn) and the commanded width (mm). Empty if the world
// holds no movable object.
nlohmann::ordered_json GraspStartFields(const world::World& world, double commanded_width_m);

}  // namespace tts::episode
