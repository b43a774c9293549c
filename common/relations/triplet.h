#pragma once
// A subgoal of TTS: the relation r between two instances, (x, r, y), e.g.
// (red_block, on, yellow_block) or (gripper, grasped, potato). The relation names are those of
// common/relations/vocabulary.h.

#include <string>

namespace tts::relations {

struct Triplet {
  std::string subject;
  std::string relation;
  std::string object;

  bool operator==(const Triplet& o) const {
    return subject == o.subject && relation == o.relation && object == o.object;
  }
  bool operator!=(const Triplet& o) const { return !(*this == o); }
  bool operator<(const Triplet& o) const {
    if (subject != o.subject) return subject < o.subject;
    if (relation != o.relation) return relation < o.relation;
    return object < o.object;
  }
  // "(red_block, on, yellow_block)"
  std::string ToString() const { return "(" + subject + ", " + relation + ", " + object + ")"; }
};

}  // namespace tts::relations
