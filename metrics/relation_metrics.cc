#include "metrics/relation_metrics.h"

#include <algorithm>
#include <stdexcept>

namespace tts::metrics {

ChangeMatch MatchChanges(const std::vector<RelationEvent>& truth, const std::vector<RelationEvent>& flags,
                         double early_s, double late_s) {
  if (early_s < 0 || late_s < 0) throw std::invalid_argument("change matching: windows must be >= 0");
  std::vector<const RelationEvent*> t, f;
  for (const auto& e : truth) t.push_back(&e);
  for (const auto& e : flags) f.push_back(&e);
  auto by_time = [](const RelationEvent* a, const RelationEvent* b) { return a->t_s < b->t_s; };
  std::stable_sort(t.begin(), t.end(), by_time);
  std::stable_sort(f.begin(), f.end(), by_time);
  std::vector<bool> used(f.size(), false);
  ChangeMatch m;
  m.true_changes = static_cast<int>(t.size());
  m.flags = static_cast<int>(f.size());
  for (const auto* c : t) {
    bool found = false;
    for (size_t k = 0; k < f.size() && !found; ++k) {
      const auto* g = f[k];
      if (used[k] || g->subject != c->subject || g->object != c->object || g->to != c->to) continue;
      if (g->t_s < c->t_s - early_s || g->t_s > c->t_s + late_s) continue;
      used[k] = true;
      ++m.detected;
      ++m.matched_flags;
      m.delays_s.push_back(g->t_s - c->t_s);
      found = true;
    }
    if (!found) m.missed.push_back(*c);
  }
  return m;
}

void Accumulate(ChangeMatch* a, const ChangeMatch& b) {
  a->true_changes += b.true_changes;
  a->detected += b.detected;
  a->flags += b.flags;
  a->matched_flags += b.matched_flags;
  a->delays_s.insert(a->delays_s.end(), b.delays_s.begin(), b.delays_s.end());
  a->missed.insert(a->missed.end(), b.missed.begin(), b.missed.end());
}

}  // namespace tts::metrics
