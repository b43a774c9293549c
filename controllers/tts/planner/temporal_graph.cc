#include "controllers/tts/planner/temporal_graph.h"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace tts::planner {

int TemporalGraph::AddNode(const Triplet& t) {
  auto [it, added] = node_index_.emplace(t, static_cast<int>(nodes_.size()));
  if (added) {
    nodes_.push_back({});
    nodes_.back().triplet = t;
  }
  return it->second;
}

void TemporalGraph::AddPath(const std::vector<Triplet>& path, int demo) {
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

int TemporalGraph::FindNode(const Triplet& t) const {
  const auto it = node_index_.find(t);
  return it == node_index_.end() ? -1 : it->second;
}

int TemporalGraph::FindEdge(int from, int to) const {
  const auto it = edge_index_.find({from, to});
  return it == edge_index_.end() ? -1 : it->second;
}

std::vector<int> TemporalGraph::StartNodes() const {
  std::vector<int> out;
  for (size_t i = 0; i < nodes_.size(); ++i)
    if (nodes_[i].starts > 0) out.push_back(static_cast<int>(i));
  return out;
}

std::vector<int> TemporalGraph::BranchNodes() const {
  std::vector<int> out;
  for (size_t i = 0; i < nodes_.size(); ++i)
    if (nodes_[i].out.size() > 1) out.push_back(static_cast<int>(i));
  return out;
}

std::vector<int> TemporalGraph::Successors(int node) const {
  std::vector<int> out;
  if (node < 0 || node >= static_cast<int>(nodes_.size())) return out;
  for (int e : nodes_[node].out) out.push_back(edges_[e].to);
  return out;
}

int TemporalGraph::max_edge_count() const {
  int m = 0;
  for (const Edge& e : edges_) m = std::max(m, e.count);
  return m;
}

std::string GraphToJson(const TemporalGraph& graph) {
  nlohmann::ordered_json j;
  j["paths"] = graph.paths();
  j["empty_paths"] = graph.empty_paths();
  j["nodes"] = nlohmann::ordered_json::array();
  for (const auto& n : graph.nodes()) {
    j["nodes"].push_back({{"subject", n.triplet.subject},
                          {"relation", n.triplet.relation},
                          {"object", n.triplet.object},
                          {"visits", n.visits},
                          {"starts", n.starts},
                          {"ends", n.ends}});
  }
  j["edges"] = nlohmann::ordered_json::array();
  for (const auto& e : graph.edges()) {
    j["edges"].push_back({{"from", e.from}, {"to", e.to}, {"count", e.count}, {"demos", e.demos}});
  }
  return j.dump(1);
}

namespace {

[[noreturn]] void Bad(const std::string& source, const std::string& key, const std::string& expected) {
  throw std::runtime_error(source + ": key '" + key + "': expected " + expected);
}

const nlohmann::json& Member(const nlohmann::json& object, const char* key, const std::string& source,
                             const std::string& where) {
  if (!object.is_object()) Bad(source, where, "an object");
  const auto it = object.find(key);
  if (it == object.end()) Bad(source, where + "." + key, "a value (missing)");
  return *it;
}

int IntMember(const nlohmann::json& object, const char* key, const std::string& source, const std::string& where,
              int min_value) {
  const nlohmann::json& v = Member(object, key, source, where);
  if (!v.is_number_integer() || v.get<long long>() < min_value)
    Bad(source, where + "." + key, "a whole number >= " + std::to_string(min_value));
  return v.get<int>();
}

std::string StringMember(const nlohmann::json& object, const char* key, const std::string& source,
                         const std::string& where) {
  const nlohmann::json& v = Member(object, key, source, where);
  if (!v.is_string() || v.get<std::string>().empty()) Bad(source, where + "." + key, "a non-empty string");
  return v.get<std::string>();
}

}  // namespace

TemporalGraph GraphFromJson(const std::string& text, const std::string& source) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw std::runtime_error(source + ": not a temporal graph (JSON parse error: " + e.what() + ")");
  }
  if (!j.is_object()) Bad(source, "(root)", "an object with 'nodes' and 'edges'");
  TemporalGraph g;
  // paths/empty_paths are optional (graphs written before they were recorded).
  if (j.contains("paths")) g.paths_ = IntMember(j, "paths", source, "(root)", 0);
  if (j.contains("empty_paths")) g.empty_paths_ = IntMember(j, "empty_paths", source, "(root)", 0);
  const nlohmann::json& nodes = Member(j, "nodes", source, "(root)");
  const nlohmann::json& edges = Member(j, "edges", source, "(root)");
  if (!nodes.is_array()) Bad(source, "nodes", "an array");
  if (!edges.is_array()) Bad(source, "edges", "an array");
  for (size_t i = 0; i < nodes.size(); ++i) {
    const std::string where = "nodes[" + std::to_string(i) + "]";
    TemporalGraph::Node n;
    n.triplet = {StringMember(nodes[i], "subject", source, where), StringMember(nodes[i], "relation", source, where),
                 StringMember(nodes[i], "object", source, where)};
    n.visits = IntMember(nodes[i], "visits", source, where, 0);
    n.starts = IntMember(nodes[i], "starts", source, where, 0);
    n.ends = IntMember(nodes[i], "ends", source, where, 0);
    if (!g.node_index_.emplace(n.triplet, static_cast<int>(i)).second)
      Bad(source, where, "a triplet not listed before (" + n.triplet.ToString() + " repeats)");
    g.nodes_.push_back(std::move(n));
  }
  const int num_nodes = static_cast<int>(g.nodes_.size());
  for (size_t k = 0; k < edges.size(); ++k) {
    const std::string where = "edges[" + std::to_string(k) + "]";
    TemporalGraph::Edge e;
    e.from = IntMember(edges[k], "from", source, where, 0);
    e.to = IntMember(edges[k], "to", source, where, 0);
    if (e.from >= num_nodes) Bad(source, where + ".from", "a node index < " + std::to_string(num_nodes));
    if (e.to >= num_nodes) Bad(source, where + ".to", "a node index < " + std::to_string(num_nodes));
    e.count = IntMember(edges[k], "count", source, where, 1);
    const nlohmann::json& demos = Member(edges[k], "demos", source, where);
    if (!demos.is_array()) Bad(source, where + ".demos", "an array of demo ids");
    for (const auto& d : demos) {
      if (!d.is_number_integer()) Bad(source, where + ".demos", "an array of demo ids (whole numbers)");
      e.demos.push_back(d.get<int>());
    }
    if (!g.edge_index_.emplace(std::pair{e.from, e.to}, static_cast<int>(k)).second)
      Bad(source, where,
          "an edge not listed before (" + std::to_string(e.from) + " -> " + std::to_string(e.to) + " repeats)");
    g.nodes_[e.from].out.push_back(static_cast<int>(k));
    g.nodes_[e.to].in.push_back(static_cast<int>(k));
    g.edges_.push_back(std::move(e));
  }
  return g;
}

TemporalGraph LoadTemporalGraph(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read the temporal graph file");
  std::ostringstream s;
  s << in.rdbuf();
  return GraphFromJson(s.str(), path);
}

}  // namespace tts::planner
