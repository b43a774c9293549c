#include "harness/learn/temporal_graph.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace tts::learn {
namespace {

dataset::Transition T(int frame, const std::string& x, const std::string& r0, const std::string& r1,
                      const std::string& y) {
  return {frame, frame, x, r0, r1, y};
}

// Two synthetic demos stacking in different orders: the true graph branches at the start; the
// "perceived" one misses a change of the second demo and adds a spurious one.
TEST(TemporalGraph, AgreementCountsCommonNodesAndEdges) {
  const std::vector<std::vector<dataset::Transition>> truth = {
      {T(10, "a", "apart", "on", "b"), T(20, "c", "apart", "on", "a")},
      {T(10, "c", "apart", "on", "b"), T(20, "a", "apart", "on", "c")}};
  const std::vector<std::vector<dataset::Transition>> perceived = {
      {T(12, "a", "apart", "on", "b"), T(22, "c", "apart", "on", "a")},
      {T(12, "c", "apart", "on", "b"), T(15, "c", "on", "apart", "b")}};
  const auto gt = inspect::BuildTransitionGraph(truth);
  const auto gp = inspect::BuildTransitionGraph(perceived);
  EXPECT_EQ(gt.BranchNodes().size(), 0u);  // two start nodes, no shared node with two successors
  EXPECT_EQ(gt.StartNodes().size(), 2u);
  const GraphAgreement a = CompareGraphs(gp, gt);
  EXPECT_EQ(a.true_edges, 4);
  EXPECT_EQ(a.perceived_edges, 4);
  // Common: (a apart b)->(a on b), (a on b)->(c on a), (c apart b)->(c on b).
  EXPECT_EQ(a.common_edges, 3);
  EXPECT_DOUBLE_EQ(a.edge_precision(), 0.75);
  EXPECT_DOUBLE_EQ(a.edge_recall(), 0.75);
  const auto j = nlohmann::json::parse(GraphJson(gt));
  EXPECT_EQ(j["edges"].size(), 4u);
  EXPECT_EQ(j["nodes"][0]["subject"], "a");
  EXPECT_EQ(j["nodes"][0]["relation"], "apart");
}

}  // namespace
}  // namespace tts::learn
