#include "harness/inspect/transition_graph.h"

#include <algorithm>
#include <numeric>

#include "harness/inspect/dataset_input.h"
#include "scenarios/relations.h"

namespace tts::inspect {

std::vector<Triplet> ExecutionPath(const std::vector<dataset::Transition>& transitions) {
  std::vector<size_t> order(transitions.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return transitions[a].frame_end < transitions[b].frame_end; });
  std::vector<Triplet> path;
  auto push = [&path](Triplet t) {
    if (path.empty() || path.back() != t) path.push_back(std::move(t));
  };
  for (size_t i : order) {
    const dataset::Transition& t = transitions[i];
    if (path.empty()) push({t.subject, t.relation_from, t.object});
    push({t.subject, t.relation_to, t.object});
  }
  return path;
}

std::vector<dataset::Transition> Filtered(const std::vector<dataset::Transition>& transitions,
                                          const GraphFilter& filter) {
  std::vector<dataset::Transition> out;
  for (const dataset::Transition& t : transitions)
    if (!filter.drop_gripper || (t.subject != scenarios::kGripper && t.object != scenarios::kGripper)) out.push_back(t);
  return out;
}

TransitionGraph BuildTransitionGraph(const std::vector<dataset::DemoInfo>& demos, const GraphFilter& filter) {
  TransitionGraph g;
  for (const dataset::DemoInfo& d : demos) g.AddPath(ExecutionPath(Filtered(d.transitions, filter)), d.index);
  return g;
}

TransitionGraph BuildTransitionGraph(const std::vector<std::vector<dataset::Transition>>& demos) {
  TransitionGraph g;
  for (size_t i = 0; i < demos.size(); ++i) g.AddPath(ExecutionPath(demos[i]), static_cast<int>(i));
  return g;
}

TransitionGraph LoadTransitionGraph(const std::string& path, const GraphFilter& filter) {
  const dataset::DatasetReader reader = OpenDataset(path);
  return BuildTransitionGraph(reader.demos(), filter);
}

}  // namespace tts::inspect
