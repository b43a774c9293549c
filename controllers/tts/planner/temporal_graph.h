#pragma once
// The temporal graph of TTS's task planner (paper Sec. IV-A, ARCHITECTURE §7): the triplet
// transitions observed in a family's demonstrations (built from the relation predictor's
// perceived changes on the human videos by `tts graph build`, harness/learn/temporal_graph.h).
//
// Definition. Nodes are triplets (x, r, y). Each demo is one execution path: its transitions
// in frame order, (x_1, r_1 -> r'_1, y_1), ..., (x_n, r_n -> r'_n, y_n), give the path
//   (x_1, r_1, y_1) -> (x_1, r'_1, y_1) -> (x_2, r'_2, y_2) -> ... -> (x_n, r'_n, y_n),
// i.e. the path starts at the first transition's precondition and each transition's
// resulting triplet follows the previous one. A triplet equal to the one before it is not
// repeated. Edges equal across (or within) demos are merged and counted, so demos that
// execute the same steps in different orders add branches: nodes with several successors.
// Per node, `visits` counts how often paths pass through it, `starts` and `ends` how many
// paths begin and end there. The row of a node (its successors) masks the planner's next
// candidates.

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "common/relations/triplet.h"

namespace tts::planner {

using relations::Triplet;

class TemporalGraph {
 public:
  struct Node {
    Triplet triplet;
    int visits = 0;
    int starts = 0;
    int ends = 0;
    std::vector<int> out;  // indices into edges(), in order of first observation
    std::vector<int> in;
  };
  struct Edge {
    int from = -1, to = -1;  // node indices
    int count = 0;           // times observed
    std::vector<int> demos;  // the demos (DemoInfo::index, or the caller's id) it was seen in, ascending
  };

  // Adds one execution path, seen in demo `demo`. A path of fewer than 2 triplets adds its
  // node (if any) as start and end, and no edge.
  void AddPath(const std::vector<Triplet>& path, int demo);

  const std::vector<Node>& nodes() const { return nodes_; }  // in order of first appearance
  const std::vector<Edge>& edges() const { return edges_; }
  int paths() const { return paths_; }              // non-empty paths added
  int empty_paths() const { return empty_paths_; }  // empty paths added (demos without transitions)

  int FindNode(const Triplet& t) const;         // -1 if absent
  int FindEdge(int from, int to) const;         // -1 if absent
  std::vector<int> StartNodes() const;          // nodes with starts > 0
  std::vector<int> BranchNodes() const;         // nodes with more than one successor
  std::vector<int> Successors(int node) const;  // the node's row: successor nodes, in edge order
  int max_edge_count() const;

  // The graph as JSON and back (GraphToJson / GraphFromJson below need these).
  friend std::string GraphToJson(const TemporalGraph& graph);
  friend TemporalGraph GraphFromJson(const std::string& text, const std::string& source);

 private:
  int AddNode(const Triplet& t);

  std::vector<Node> nodes_;
  std::vector<Edge> edges_;
  std::map<Triplet, int> node_index_;
  std::map<std::pair<int, int>, int> edge_index_;
  int paths_ = 0;
  int empty_paths_ = 0;
};

// {"paths", "empty_paths", "nodes": [{"subject","relation","object","visits","starts","ends"}...],
//  "edges": [{"from","to","count","demos"}...]} with node indices.
std::string GraphToJson(const TemporalGraph& graph);
// Throws std::runtime_error naming `source`, the key and what was expected (bad JSON, missing
// or mistyped keys, edge ends outside the nodes, repeated nodes or edges).
TemporalGraph GraphFromJson(const std::string& text, const std::string& source);
// Reads a graph file; throws std::runtime_error naming it if it cannot be read or is malformed.
TemporalGraph LoadTemporalGraph(const std::string& path);

}  // namespace tts::planner
