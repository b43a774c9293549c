#include "harness/inspect/graph_dot.h"

#include <cstdio>
#include <sstream>

namespace tts::inspect {
namespace {

std::string Quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out + "\"";
}

}  // namespace

void WriteDot(const TransitionGraph& graph, std::ostream& out, const DotOptions& options) {
  out << "digraph transitions {\n";
  out << "  rankdir=" << options.rankdir << ";\n";
  if (!options.title.empty()) out << "  label=" << Quoted(options.title) << ";\n  labelloc=t;\n";
  out << "  node [fontname=\"Helvetica\", fontsize=11];\n  edge [fontname=\"Helvetica\", fontsize=10];\n";
  for (size_t i = 0; i < graph.nodes().size(); ++i) {
    const TransitionGraph::Node& n = graph.nodes()[i];
    const Triplet& t = n.triplet;
    out << "  n" << i << " [label=" << Quoted(t.subject + " " + t.relation + " " + t.object)
        << ", shape=" << (n.starts > 0 ? "box, style=bold" : "ellipse") << (n.ends > 0 ? ", peripheries=2" : "")
        << "];\n";
  }
  const double max_count = graph.max_edge_count() > 0 ? graph.max_edge_count() : 1;
  char width[32];
  for (const TransitionGraph::Edge& e : graph.edges()) {
    std::snprintf(width, sizeof width, "%.2f", 1.0 + 4.0 * e.count / max_count);
    out << "  n" << e.from << " -> n" << e.to << " [label=\"" << e.count << "\", penwidth=" << width << "];\n";
  }
  out << "}\n";
}

std::string ToDot(const TransitionGraph& graph, const DotOptions& options) {
  std::ostringstream s;
  WriteDot(graph, s, options);
  return s.str();
}

}  // namespace tts::inspect
