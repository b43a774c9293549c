#include "harness/collect/relation_segments.h"

#include <algorithm>
#include <stdexcept>

namespace tts::collect {

std::vector<dataset::Transition> FindTransitions(const std::vector<std::vector<int>>& codes,
                                                 const std::vector<dataset::RelationPair>& pairs,
                                                 const std::vector<std::string>& vocabulary, int min_hold_frames) {
  std::vector<dataset::Transition> out;
  if (codes.empty()) return out;
  const size_t P = pairs.size();
  for (const auto& row : codes) {
    if (row.size() != P) throw std::invalid_argument("FindTransitions: a frame's table does not match the pairs");
    for (int c : row)
      if (c < 0 || c >= static_cast<int>(vocabulary.size()))
        throw std::invalid_argument("FindTransitions: relation code outside the vocabulary");
  }
  const int hold = std::max(1, min_hold_frames);
  const int T = static_cast<int>(codes.size());
  std::vector<int> stable = codes[0];  // the debounced relation of each pair
  std::vector<int> run_start(P, 0);    // first frame of the current run of the same raw code
  int last_change = 0;
  for (int t = 1; t < T; ++t) {
    std::vector<std::pair<int, size_t>> changes;  // (change frame, pair)
    for (size_t p = 0; p < P; ++p) {
      if (codes[t][p] != codes[t - 1][p]) run_start[p] = t;
      const int run = t - run_start[p] + 1;
      if (codes[t][p] != stable[p] && run == hold) changes.emplace_back(run_start[p], p);
    }
    std::sort(changes.begin(), changes.end());
    for (const auto& [frame, p] : changes) {
      dataset::Transition tr;
      tr.frame_start = std::min(last_change, frame);
      tr.frame_end = frame;
      tr.subject = pairs[p].subject;
      tr.relation_from = vocabulary[static_cast<size_t>(stable[p])];
      tr.relation_to = vocabulary[static_cast<size_t>(codes[t][p])];
      tr.object = pairs[p].object;
      out.push_back(tr);
      stable[p] = codes[t][p];
    }
    if (!changes.empty()) last_change = changes.back().first;
  }
  // Segments that started before an earlier-listed change are fine; keep them in frame order.
  std::stable_sort(out.begin(), out.end(), [](const dataset::Transition& a, const dataset::Transition& b) {
    return a.frame_end < b.frame_end;
  });
  return out;
}

}  // namespace tts::collect
