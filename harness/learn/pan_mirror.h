#pragma once
// A training augmentation of the relation models for the scale: the same frame with the two
// pans' nouns swapped. The pan the perception stand-in calls left_pan is called right_pan and
// the other way round; every labelled pair follows its instances' new nouns, and the scale's
// relation flips (lower <-> higher; level stays). The pixels, depth and geometry are the
// frame's own.
//
// Why: the annotated demos show the scale almost only with the left pan lower (the frogs start
// there) or level; the left pan higher, what an overshoot or DSB Perturbed's "fewer frogs"
// leaves, is nearly absent, and both the LTP and the verifier read it as level though the
// pans' centroids are 7 cm apart in height (docs/relation_predictor.md, "The left pan higher").
// Mirrored, each "lower" frame is also a "higher" one. Alone it is not enough: a mirrored frame
// has its pans on the other side of the image too, and a model reads the side as well as the
// height (on dsb_perturbed 2102 the LTP's `higher` rose from 0.19 to 0.29 only); it is meant to
// go with demos that show the tilt (tts collect --scale-trial).

#include <string>
#include <vector>

#include "controllers/tts/perception/instance_view.h"

namespace tts::learn {

// left_pan <-> right_pan; any other noun unchanged.
std::string MirrorPanNoun(const std::string& noun);

// Whether any view perceives a pan (a frame worth mirroring).
bool PerceivesPan(const std::vector<std::vector<perception::InstanceView>>& per_view);

// Swaps the pans' nouns in every view, in place.
void MirrorPanLabels(std::vector<std::vector<perception::InstanceView>>* per_view);

struct LabelledPair {
  std::string subject, object;
  int code = -1;  // relation code (common/relations/vocabulary.h)
};
// The true relation of (subject, object) as the mirrored frame names it: the nouns mirrored;
// the scale pair stays (left_pan, right_pan) with lower and higher swapped.
LabelledPair MirrorPair(const std::string& subject, const std::string& object, int code);

}  // namespace tts::learn
