#include "common/relations/vocabulary.h"

#include <algorithm>
#include <stdexcept>

namespace tts::relations {

const std::vector<std::string>& Vocabulary() {
  static const std::vector<std::string> v{kOn, kIn, kOver, kApart, kGrasped, kNotGrasped, kLower, kLevel, kHigher};
  return v;
}

int Code(const std::string& relation) {
  const std::vector<std::string>& v = Vocabulary();
  const auto it = std::find(v.begin(), v.end(), relation);
  if (it == v.end()) throw std::invalid_argument("relation \"" + relation + "\" is not in the relation vocabulary");
  return static_cast<int>(it - v.begin());
}

const std::string& Name(int code) {
  const std::vector<std::string>& v = Vocabulary();
  if (code < 0 || code >= static_cast<int>(v.size()))
    throw std::out_of_range("relation code " + std::to_string(code) + " is outside the vocabulary (0.." +
                            std::to_string(v.size() - 1) + ")");
  return v[code];
}

PairKind KindOf(const std::string& x, const std::string& y) {
  if (x == kGripper) return PairKind::kGripperObject;
  if (x == kLeftPan && y == kRightPan) return PairKind::kScale;
  return PairKind::kObjectObject;
}

const std::vector<std::string>& Feasible(PairKind kind) {
  static const std::vector<std::string> object_object{kApart, kOn, kIn, kOver};
  static const std::vector<std::string> gripper_object{kNotGrasped, kOver, kGrasped};
  static const std::vector<std::string> scale{kLevel, kLower, kHigher};
  switch (kind) {
    case PairKind::kObjectObject:
      return object_object;
    case PairKind::kGripperObject:
      return gripper_object;
    case PairKind::kScale:
      return scale;
  }
  return object_object;
}

bool IsFeasible(PairKind kind, const std::string& relation) {
  const std::vector<std::string>& f = Feasible(kind);
  return std::find(f.begin(), f.end(), relation) != f.end();
}

}  // namespace tts::relations
