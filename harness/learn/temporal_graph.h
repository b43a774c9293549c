#pragma once
// Item 5: the temporal graph of a set of demos (the human videos of a family) from the
// relation predictor's own perceived changes, not the true labels: the LTP runs over every
// demo at the check cadence, each windowed-argmax flag (x, r -> r', y) is a transition, and
// the demo's transitions in order make one execution path of inspect::TransitionGraph (nodes
// are triplets; equal edges merge, different orders branch). Agreement with the graph of the
// true transitions is edge precision and recall.

#include <string>
#include <vector>

#include "harness/inspect/transition_graph.h"
#include "harness/learn/ltp_evaluation.h"

namespace tts::learn {

struct PerceivedGraph {
  inspect::TransitionGraph perceived, truth;
  int demos = 0;
};

// Both graphs of every demo of `file` (annotated or not: a graph uses no labels), or of its first
// options.max_demos_per_file.
PerceivedGraph BuildPerceivedGraph(relation::LtpPredictor& ltp, const std::string& file, const LtpEvalOptions& options,
                                   const inspect::GraphFilter& filter);

struct GraphAgreement {
  int perceived_edges = 0, true_edges = 0, common_edges = 0;
  int perceived_nodes = 0, true_nodes = 0, common_nodes = 0;
  double edge_precision() const { return perceived_edges ? static_cast<double>(common_edges) / perceived_edges : 0; }
  double edge_recall() const { return true_edges ? static_cast<double>(common_edges) / true_edges : 0; }
};
// Edges are compared by their end triplets.
GraphAgreement CompareGraphs(const inspect::TransitionGraph& perceived, const inspect::TransitionGraph& truth);

// The graph's JSON (planner::GraphToJson; planner::LoadTemporalGraph reads it back).
std::string GraphJson(const inspect::TransitionGraph& graph);

}  // namespace tts::learn
