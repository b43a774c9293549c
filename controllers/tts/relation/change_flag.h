#pragma once
// Item 3b: the windowed argmax over the LTP's checks. The LTP flips for single frames, so a
// pair's relation counts as changed only when the argmax of its last `window` checks agree on
// a relation other than the pair's current one; then a flag is raised (the cascade asks the
// verifier to confirm it) and the current relation becomes the new one. The first check of a
// pair sets its current relation without a flag.

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace tts::relation {

struct Flag {
  std::string subject, object;
  int from = -1, to = -1;  // relation codes
};

class ChangeFlagger {
 public:
  // Throws std::invalid_argument unless window >= 1.
  explicit ChangeFlagger(int window);

  // One check of pair (subject, object): the argmax code of its feasible logits. Returns the
  // flag if this check completes a change.
  std::optional<Flag> Observe(const std::string& subject, const std::string& object, int argmax);
  // The pair's current (debounced) relation, -1 before its first check.
  int Current(const std::string& subject, const std::string& object) const;
  // Sets a pair's current relation (e.g. when the verifier rejects a flag and keeps the old one,
  // or confirms another) and clears its window.
  void Set(const std::string& subject, const std::string& object, int code);
  void Reset() { pairs_.clear(); }
  int window() const { return window_; }

 private:
  struct PairState {
    int current = -1;
    std::vector<int> recent;  // the last <= window argmaxes, oldest first
  };
  int window_;
  std::map<std::pair<std::string, std::string>, PairState> pairs_;
};

// The argmax over the feasible entries of one pair's logits (feasible[r] != 0); -1 if none is.
int FeasibleArgmax(const float* logits, const unsigned char* feasible, int num_relations);

}  // namespace tts::relation
