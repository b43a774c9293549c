#pragma once
// The segments of a demo where a relation changed, from its per-frame relation table (the
// paper's temporal-graph procedure: when consecutive tables differ by (x, r, y) -> (x, r', y),
// that is a transition). The true table flickers for a frame or two while a hand passes over
// an object or a block settles, so a pair's relation counts as changed only once the new one
// has held for `min_hold_frames` consecutive frames; the change happens at the first of them.
// A transition's segment runs from the previous change of any pair (or frame 0) to its own
// change frame, so consecutive segments chain and cover the demo's progress.

#include <string>
#include <vector>

#include "harness/dataset/dataset_types.h"

namespace tts::collect {

// codes[t][p]: relation code of pair p at frame t (indices into vocabulary).
std::vector<dataset::Transition> FindTransitions(const std::vector<std::vector<int>>& codes,
                                                 const std::vector<dataset::RelationPair>& pairs,
                                                 const std::vector<std::string>& vocabulary, int min_hold_frames);

}  // namespace tts::collect
