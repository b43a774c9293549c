#include "harness/learn/temporal_graph.h"

#include <set>

#include <nlohmann/json.hpp>

namespace tts::learn {

PerceivedGraph BuildPerceivedGraph(relation::LtpPredictor& ltp, const std::string& file, const LtpEvalOptions& options,
                                   const inspect::GraphFilter& filter) {
  dataset::DatasetReader reader(file);
  std::vector<std::vector<dataset::Transition>> perceived, truth;
  for (const auto& demo : reader.demos()) {
    if (options.max_demos_per_file > 0 && static_cast<int>(perceived.size()) >= options.max_demos_per_file) break;
    const DemoRun run = RunLtpOverDemo(ltp, reader, demo, options);
    perceived.push_back(inspect::Filtered(run.flags, filter));
    truth.push_back(inspect::Filtered(demo.transitions, filter));
  }
  PerceivedGraph g;
  g.perceived = inspect::BuildTransitionGraph(perceived);
  g.truth = inspect::BuildTransitionGraph(truth);
  g.demos = static_cast<int>(perceived.size());
  return g;
}

GraphAgreement CompareGraphs(const inspect::TransitionGraph& perceived, const inspect::TransitionGraph& truth) {
  auto edges = [](const inspect::TransitionGraph& g) {
    std::set<std::pair<relations::Triplet, relations::Triplet>> s;
    for (const auto& e : g.edges()) s.insert({g.nodes()[e.from].triplet, g.nodes()[e.to].triplet});
    return s;
  };
  auto nodes = [](const inspect::TransitionGraph& g) {
    std::set<relations::Triplet> s;
    for (const auto& n : g.nodes()) s.insert(n.triplet);
    return s;
  };
  const auto ep = edges(perceived), et = edges(truth);
  const auto np = nodes(perceived), nt = nodes(truth);
  GraphAgreement a;
  a.perceived_edges = static_cast<int>(ep.size());
  a.true_edges = static_cast<int>(et.size());
  for (const auto& e : ep) a.common_edges += et.count(e) ? 1 : 0;
  a.perceived_nodes = static_cast<int>(np.size());
  a.true_nodes = static_cast<int>(nt.size());
  for (const auto& n : np) a.common_nodes += nt.count(n) ? 1 : 0;
  return a;
}

std::string GraphJson(const inspect::TransitionGraph& graph) { return planner::GraphToJson(graph); }

}  // namespace tts::learn
