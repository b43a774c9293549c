#pragma once
// The task planner's reading of the instruction (item 6a, standing in for GPT-4o's): a small
// grammar over the three families' instruction forms (scenarios/settings/*.yaml), grounded in
// the scene's nouns (the perception stand-in's labels, Observation::segmentation_labels):
//
//   dsb:  "balance the scale by placing weights in the right tray"
//           -> (left_pan, level, right_pan)
//   ss:   "stack the blocks from bottom to top: <noun>, <noun>, ..., <noun>"
//           -> (n2, on, n1), (n3, on, n2), ...
//   dpp:  "put the <noun> into the <noun>[, the <noun> into the <noun>]... [and the <noun> into the <noun>]"
//           -> (x, in, B) per phrase
//
// A noun phrase ("bitter melon") names the scene noun with its spaces as underscores
// ("bitter_melon"); one that names no scene noun is an error. Matching ignores case and
// surrounding spaces.

#include <string>
#include <vector>

#include "common/relations/triplet.h"

namespace tts::planner {

using relations::Triplet;

enum class TaskForm { kBalance, kStack, kPlace };

struct ParsedInstruction {
  TaskForm form = TaskForm::kStack;
  std::vector<Triplet> goal;  // in the instruction's order (stacks bottom up)
};

// Throws std::invalid_argument quoting the instruction and saying which form was expected or
// which noun phrase names no scene noun.
ParsedInstruction ParseInstruction(const std::string& instruction, const std::vector<std::string>& scene_nouns);

std::string ToString(TaskForm form);  // "balance", "stack", "place"

}  // namespace tts::planner
