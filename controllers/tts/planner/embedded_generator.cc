// The embedded next-triplet generator (triplet_generator.h).

#include <algorithm>
#include <map>
#include <set>

#include "common/relations/vocabulary.h"
#include "controllers/tts/planner/triplet_generator.h"

namespace tts::planner {
namespace {

namespace rel = relations;

bool IsWeight(const std::string& noun) {
  return noun != rel::kGripper && noun != rel::kLeftPan && noun != rel::kRightPan;
}

class EmbeddedGenerator final : public TripletGenerator {
 public:
  std::string name() const override { return "embedded"; }
  void Reset() override { seen_.clear(); }
  void Forget() override { seen_.clear(); }

  GeneratorAnswer Next(const GeneratorQuery& q) override {
    switch (q.instruction.form) {
      case TaskForm::kStack:
        return Stack(q);
      case TaskForm::kPlace:
        return Place(q);
      case TaskForm::kBalance:
        return Balance(q);
    }
    return {};
  }

 private:
  // The goal relations in order; the first candidate among them that can be made now.
  GeneratorAnswer Stack(const GeneratorQuery& q) {
    const auto& goal = q.instruction.goal;
    for (const Triplet& g : goal) {
      if (q.table.Holds(g)) continue;
      if (std::find(q.candidates.begin(), q.candidates.end(), g) == q.candidates.end()) continue;
      // Its support must stand where the goal wants it (or be the bottom block).
      bool support_ok = true;
      for (const Triplet& h : goal)
        if (h.subject == g.object && !q.table.Holds(h)) support_ok = false;
      if (!support_ok) continue;
      // Nothing may lie on the moved block, nor another block on the support.
      bool free = true;
      for (const auto& [pair, relation] : q.table.pairs()) {
        if (relation != rel::kOn) continue;
        if (pair.second == g.subject || (pair.second == g.object && pair.first != g.subject)) free = false;
      }
      if (!free) continue;
      return {g, "stack " + g.ToString() + ": the next goal relation whose support holds"};
    }
    return {std::nullopt, "no candidate stacks a goal relation whose support holds"};
  }

  GeneratorAnswer Place(const GeneratorQuery& q) {
    for (const Triplet& g : q.instruction.goal) {
      if (q.table.Holds(g)) continue;
      if (std::find(q.candidates.begin(), q.candidates.end(), g) == q.candidates.end()) continue;
      return {g, "put " + g.ToString() + ": the next goal relation not holding"};
    }
    return {std::nullopt, "no candidate puts an object where the goal wants it"};
  }

  // Balancing. seen_[S] = the settled scale state with the weight set S in the right pan.
  // With equal arms, more weight in the right pan raises the left one: if S gave `lower`, so
  // does every subset of S; if S gave `higher`, so does every superset. A set so implied is
  // "known to miss".
  GeneratorAnswer Balance(const GeneratorQuery& q) {
    const std::string scale = q.table.Get(rel::kLeftPan, rel::kRightPan);
    if (scale.empty()) return {std::nullopt, "the scale is not perceived"};
    std::set<std::string> in_pan;
    std::vector<std::string> weights;
    for (const std::string& n : q.nouns) {
      if (!IsWeight(n)) continue;
      weights.push_back(n);
      if (q.table.Get(n, rel::kRightPan) == rel::kIn) in_pan.insert(n);
    }
    std::sort(weights.begin(), weights.end());
    seen_[in_pan] = scale;
    if (scale == rel::kLevel) return {std::nullopt, "the scale is level"};
    const bool add = scale == rel::kLower;  // the left pan is lower: the right one needs more
    std::vector<std::pair<int, Triplet>> scored;
    for (const std::string& w : weights) {
      const bool is_in = in_pan.count(w) > 0;
      if (add == is_in) continue;
      const Triplet t{w, add ? rel::kIn : rel::kApart, rel::kRightPan};
      if (std::find(q.candidates.begin(), q.candidates.end(), t) == q.candidates.end()) continue;
      std::set<std::string> next = in_pan;
      if (add)
        next.insert(w);
      else
        next.erase(w);
      // 2: leads to a set not known to miss; 1: from there one more move reaches one; 0: neither.
      int score = KnownToMiss(next) ? 0 : 2;
      if (score == 0) {
        for (const std::string& v : weights) {
          std::set<std::string> after = next;
          if (after.count(v))
            after.erase(v);
          else
            after.insert(v);
          if (after != in_pan && !KnownToMiss(after)) score = 1;
        }
      }
      scored.push_back({score, t});
    }
    if (scored.empty())
      return {std::nullopt, std::string("the left pan is ") + scale + " but no candidate " +
                                (add ? "adds a weight" : "takes a weight out")};
    // Highest score; names (sorted) break ties.
    std::stable_sort(scored.begin(), scored.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    const Triplet& t = scored.front().second;
    return {t, std::string("left pan ") + scale + ": " + (add ? "add " : "take out ") + t.subject +
                   (scored.front().first == 2 ? "" : " (every nearer weight set is known to miss)")};
  }

  bool KnownToMiss(const std::set<std::string>& s) const {
    for (const auto& [set, state] : seen_) {
      if (state == rel::kLower && std::includes(set.begin(), set.end(), s.begin(), s.end())) return true;
      if (state == rel::kHigher && std::includes(s.begin(), s.end(), set.begin(), set.end())) return true;
    }
    return false;
  }

  std::map<std::set<std::string>, std::string> seen_;
};

}  // namespace

std::unique_ptr<TripletGenerator> MakeEmbeddedGenerator() { return std::make_unique<EmbeddedGenerator>(); }

std::vector<Triplet> ActionableTriplets(const ParsedInstruction& p, const std::vector<std::string>& nouns) {
  std::vector<Triplet> out;
  switch (p.form) {
    case TaskForm::kStack:
      for (const std::string& x : nouns)
        for (const std::string& y : nouns)
          if (x != y && x != rel::kGripper && y != rel::kGripper) out.push_back({x, rel::kOn, y});
      break;
    case TaskForm::kPlace: {
      std::set<std::string> boxes;
      for (const Triplet& g : p.goal) boxes.insert(g.object);
      for (const std::string& x : nouns)
        if (x != rel::kGripper && !boxes.count(x))
          for (const std::string& b : boxes) out.push_back({x, rel::kIn, b});
      break;
    }
    case TaskForm::kBalance:
      for (const std::string& w : nouns)
        if (IsWeight(w)) {
          out.push_back({w, rel::kIn, rel::kRightPan});
          out.push_back({w, rel::kApart, rel::kRightPan});
        }
      break;
  }
  return out;
}

bool IsActionable(const ParsedInstruction& p, const Triplet& t) {
  if (t.subject == rel::kGripper || t.object == rel::kGripper) return false;
  switch (p.form) {
    case TaskForm::kStack:
      return t.relation == rel::kOn;
    case TaskForm::kPlace:
      return t.relation == rel::kIn;
    case TaskForm::kBalance:
      return t.object == rel::kRightPan && IsWeight(t.subject) && (t.relation == rel::kIn || t.relation == rel::kApart);
  }
  return false;
}

}  // namespace tts::planner
