#include "controllers/tts/relation/change_flag.h"

#include <stdexcept>

namespace tts::relation {

ChangeFlagger::ChangeFlagger(int window) : window_(window) {
  if (window < 1) throw std::invalid_argument("change flag: window must be >= 1, got " + std::to_string(window));
}

std::optional<Flag> ChangeFlagger::Observe(const std::string& subject, const std::string& object, int argmax) {
  PairState& s = pairs_[{subject, object}];
  if (s.current < 0) {
    s.current = argmax;
    s.recent.clear();
    return std::nullopt;
  }
  s.recent.push_back(argmax);
  if (static_cast<int>(s.recent.size()) > window_) s.recent.erase(s.recent.begin());
  if (static_cast<int>(s.recent.size()) < window_ || argmax == s.current) return std::nullopt;
  for (int a : s.recent) {
    if (a != argmax) return std::nullopt;
  }
  Flag f{subject, object, s.current, argmax};
  s.current = argmax;
  s.recent.clear();
  return f;
}

int ChangeFlagger::Current(const std::string& subject, const std::string& object) const {
  const auto it = pairs_.find({subject, object});
  return it == pairs_.end() ? -1 : it->second.current;
}

void ChangeFlagger::Set(const std::string& subject, const std::string& object, int code) {
  PairState& s = pairs_[{subject, object}];
  s.current = code;
  s.recent.clear();
}

int FeasibleArgmax(const float* logits, const unsigned char* feasible, int num_relations) {
  int best = -1;
  for (int r = 0; r < num_relations; ++r) {
    if (!feasible[r]) continue;
    if (best < 0 || logits[r] > logits[best]) best = r;
  }
  return best;
}

}  // namespace tts::relation
