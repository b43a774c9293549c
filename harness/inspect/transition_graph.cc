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

int TransitionGraph::AddNode(const Triplet& t) {
  auto [it, added] = node_index_.emplace(t, static_cast<int>(nodes_.size()));
  if (added) {
    nodes_.push_back({});
    nodes_.back().triplet = t;
  }
  return it->second;
}

void TransitionGraph::AddPath(const std::vector<Triplet>& path, int demo) {
  if (path.empty()) {
    ++empty_paths_;
    return;
  }
  ++paths_;
  int previous = -1;
  for (const Triplet& t : path) {
    const int n = AddNode(t);
    ++nodes_[n].visits;
    if (previous >= 0 && previous != n) {
      auto [it, added] = edge_index_.emplace(std::pair{previous, n}, static_cast<int>(edges_.size()));
      if (added) {
        edges_.push_back({previous, n, 0, {}});
        nodes_[previous].out.push_back(it->second);
        nodes_[n].in.push_back(it->second);
      }
      Edge& e = edges_[it->second];
      ++e.count;
      const auto pos = std::lower_bound(e.demos.begin(), e.demos.end(), demo);
      if (pos == e.demos.end() || *pos != demo) e.demos.insert(pos, demo);
    }
    previous = n;
  }
  ++nodes_[node_index_.at(path.front())].starts;
  ++nodes_[previous].ends;
}

int TransitionGraph::FindNode(const Triplet& t) const {
  const auto it = node_index_.find(t);
  return it == node_index_.end() ? -1 : it->second;
}

int TransitionGraph::FindEdge(int from, int to) const {
  const auto it = edge_index_.find({from, to});
  return it == edge_index_.end() ? -1 : it->second;
}

std::vector<int> TransitionGraph::StartNodes() const {
  std::vector<int> out;
  for (size_t i = 0; i < nodes_.size(); ++i)
    if (nodes_[i].starts > 0) out.push_back(static_cast<int>(i));
  return out;
}

std::vector<int> TransitionGraph::BranchNodes() const {
  std::vector<int> out;
  for (size_t i = 0; i < nodes_.size(); ++i)
    if (nodes_[i].out.size() > 1) out.push_back(static_cast<int>(i));
  return out;
}

int TransitionGraph::max_edge_count() const {
  int m = 0;
  for (const Edge& e : edges_) m = std::max(m, e.count);
  return m;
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
