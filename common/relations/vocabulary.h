#pragma once
// The relation vocabulary R of ARCHITECTURE.md §5, in one place: its names, the integer codes
// the datasets store (code i is Vocabulary()[i]; the order is part of the dataset format and
// only ever grows at the end), and which relations can hold for which kind of pair. The
// geometric definitions of each relation are in scenarios/relations.h.

#include <string>
#include <vector>

namespace tts::relations {

// Object–object.
inline constexpr const char* kOn = "on";
inline constexpr const char* kIn = "in";
inline constexpr const char* kOver = "over";  // also gripper–object (the pre-grasp pose)
inline constexpr const char* kApart = "apart";
// Gripper–object.
inline constexpr const char* kGrasped = "grasped";
inline constexpr const char* kNotGrasped = "not_grasped";
// The scale: (left_pan, r, right_pan).
inline constexpr const char* kLower = "lower";
inline constexpr const char* kLevel = "level";
inline constexpr const char* kHigher = "higher";

// The name of the robot's hand (or the human's) in triplets.
inline constexpr const char* kGripper = "gripper";
// The scale's pans, as instances of their own.
inline constexpr const char* kLeftPan = "left_pan";
inline constexpr const char* kRightPan = "right_pan";

// Every relation, by code: on, in, over, apart, grasped, not_grasped, lower, level, higher.
const std::vector<std::string>& Vocabulary();
// The code of a relation name; throws std::invalid_argument naming it if it is not in R.
int Code(const std::string& relation);
// The name of a code; throws std::out_of_range unless 0 <= code < Vocabulary().size().
const std::string& Name(int code);

// What a pair (x, y) is about, which decides the relations it can be in.
enum class PairKind {
  kObjectObject,   // on, in, over, apart
  kGripperObject,  // grasped, over, not_grasped (x is the gripper)
  kScale,          // lower, level, higher ((left_pan, r, right_pan))
};
// The kind of an ordered pair of instance names: the gripper as x makes a gripper–object
// pair, (left_pan, right_pan) the scale, anything else object–object.
PairKind KindOf(const std::string& x, const std::string& y);
// The relations feasible for a kind; the first is the one that holds when nothing else does
// (apart, not_grasped, level).
const std::vector<std::string>& Feasible(PairKind kind);
bool IsFeasible(PairKind kind, const std::string& relation);

}  // namespace tts::relations
