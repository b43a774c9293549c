#pragma once
// The triplet-transition graph observed in a set of demos, for looking at (graph_dot.h): the
// planner's own type (controllers/tts/planner/temporal_graph.h, where its definition is), built
// here from a dataset's transitions.

#include <string>
#include <vector>

#include "common/relations/triplet.h"
#include "controllers/tts/planner/temporal_graph.h"
#include "harness/dataset/dataset_types.h"

namespace tts::inspect {

using relations::Triplet;
using TransitionGraph = planner::TemporalGraph;

// The execution path of one demo's transitions, as the graph's definition says (empty if
// there are none).
std::vector<Triplet> ExecutionPath(const std::vector<dataset::Transition>& transitions);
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
