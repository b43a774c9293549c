#include "harness/learn/pan_mirror.h"

#include "common/relations/vocabulary.h"

namespace tts::learn {

namespace rel = relations;

std::string MirrorPanNoun(const std::string& noun) {
  if (noun == rel::kLeftPan) return rel::kRightPan;
  if (noun == rel::kRightPan) return rel::kLeftPan;
  return noun;
}

bool PerceivesPan(const std::vector<std::vector<perception::InstanceView>>& per_view) {
  for (const auto& view : per_view) {
    for (const auto& inst : view) {
      if (inst.label == rel::kLeftPan || inst.label == rel::kRightPan) return true;
    }
  }
  return false;
}

void MirrorPanLabels(std::vector<std::vector<perception::InstanceView>>* per_view) {
  for (auto& view : *per_view) {
    for (auto& inst : view) inst.label = MirrorPanNoun(inst.label);
  }
}

LabelledPair MirrorPair(const std::string& subject, const std::string& object, int code) {
  if (subject == rel::kLeftPan && object == rel::kRightPan) {
    static const int lower = rel::Code(rel::kLower), higher = rel::Code(rel::kHigher);
    return {subject, object, code == lower ? higher : code == higher ? lower : code};
  }
  return {MirrorPanNoun(subject), MirrorPanNoun(object), code};
}

}  // namespace tts::learn
