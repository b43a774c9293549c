#pragma once
// The triplet-transition graph observed in a set of demos, for looking at (graph_dot.h) and
// for a planner to follow.
//
// Definition. Nodes are triplets (x, r, y). Each demo is one execution path: its transitions
// in frame order (by the frame where the change happened, frame_end; stored order breaks
// ties), (x_1, r_1 -> r'_1, y_1), ..., (x_n, r_n -> r'_n, y_n), give the path
//   (x_1, r_1, y_1) -> (x_1, r'_1, y_1) -> (x_2, r'_2, y_2) -> ... -> (x_n, r'_n, y_n),
// i.e. the path starts at the first transition's precondition and each transition's
// resulting triplet follows the previous one. A triplet equal to the one before it is not
// repeated. Edges equal across (or within) demos are merged and counted, so demos that
// execute the same steps in different orders add branches: nodes with several successors.
// Per node, `visits` counts how often paths pass through it, `starts` and `ends` how many
// paths begin and end there. A demo without transitions adds nothing.

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "common/relations/triplet.h"
#include "harness/dataset/dataset_types.h"

namespace tts::inspect {

using relations::Triplet;

// The execution path of one demo's transitions, as defined above (empty if there are none).
std::vector<Triplet> ExecutionPath(const std::vector<dataset::Transition>& transitions);

class TransitionGraph {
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

  int FindNode(const Triplet& t) const;  // -1 if absent
  int FindEdge(int from, int to) const;  // -1 if absent
  std::vector<int> StartNodes() const;   // nodes with starts > 0
  std::vector<int> BranchNodes() const;  // nodes with more than one successor
  int max_edge_count() const;

 private:
  int AddNode(const Triplet& t);

  std::vector<Node> nodes_;
  std::vector<Edge> edges_;
  std::map<Triplet, int> node_index_;
  std::map<std::pair<int, int>, int> edge_index_;
  int paths_ = 0;
  int empty_paths_ = 0;
};

// Which transitions a graph is built from.
struct GraphFilter {
  // Leave out transitions of the gripper's own relations (gripper, over | grasped |
  // not_grasped, x). They recur at every step (the hand passes over and grasps each object
  // in turn), so with them every node leads back to every other and the graph no longer
  // reads as the task's order of object relations; `tts dataset graph` leaves them out
  // unless asked (--with-gripper).
  bool drop_gripper = false;
};

// The transitions the filter keeps, in their order.
std::vector<dataset::Transition> Filtered(const std::vector<dataset::Transition>& transitions,
                                          const GraphFilter& filter);

// One path per demo, in the order given; demo ids are DemoInfo::index.
TransitionGraph BuildTransitionGraph(const std::vector<dataset::DemoInfo>& demos, const GraphFilter& filter = {});
// One path per element; demo ids are the positions.
TransitionGraph BuildTransitionGraph(const std::vector<std::vector<dataset::Transition>>& demos);
// The graph of every demo of the dataset file at `path`. Throws DatasetInputError
// (dataset_input.h) on a file it cannot read.
TransitionGraph LoadTransitionGraph(const std::string& path, const GraphFilter& filter = {});

}  // namespace tts::inspect
