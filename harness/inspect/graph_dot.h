#pragma once
// Graphviz DOT text of a TransitionGraph (transition_graph.h), for `dot -Tpng`. Nodes are
// labelled "x r y"; start nodes are boxes, nodes where paths end have a double outline, and
// edges are labelled with their count, drawn wider the more often they were observed.

#include <ostream>
#include <string>

#include "harness/inspect/transition_graph.h"

namespace tts::inspect {

struct DotOptions {
  std::string title;  // graph label; none if empty
  std::string rankdir = "TB";
};

void WriteDot(const TransitionGraph& graph, std::ostream& out, const DotOptions& options = {});
std::string ToDot(const TransitionGraph& graph, const DotOptions& options = {});

}  // namespace tts::inspect
