#include "controllers/tts/planner/temporal_graph.h"

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace tts::planner {
namespace {

TemporalGraph TwoOrders() {
  TemporalGraph g;
  g.AddPath({{"a", "apart", "b"}, {"a", "on", "b"}, {"c", "on", "a"}}, 0);
  g.AddPath({{"a", "apart", "b"}, {"c", "on", "a"}, {"a", "on", "b"}}, 3);
  g.AddPath({}, 4);
  return g;
}

std::string ErrorOf(const std::string& text) {
  try {
    GraphFromJson(text, "g.json");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(TemporalGraph, JsonRoundTripKeepsNodesEdgesAndCounts) {
  const TemporalGraph g = TwoOrders();
  const TemporalGraph r = GraphFromJson(GraphToJson(g), "mem");
  ASSERT_EQ(r.nodes().size(), g.nodes().size());
  ASSERT_EQ(r.edges().size(), g.edges().size());
  EXPECT_EQ(r.paths(), 2);
  EXPECT_EQ(r.empty_paths(), 1);
  for (size_t i = 0; i < g.nodes().size(); ++i) {
    EXPECT_EQ(r.nodes()[i].triplet, g.nodes()[i].triplet);
    EXPECT_EQ(r.nodes()[i].visits, g.nodes()[i].visits);
    EXPECT_EQ(r.nodes()[i].starts, g.nodes()[i].starts);
    EXPECT_EQ(r.nodes()[i].ends, g.nodes()[i].ends);
    EXPECT_EQ(r.nodes()[i].out, g.nodes()[i].out);
    EXPECT_EQ(r.nodes()[i].in, g.nodes()[i].in);
  }
  for (size_t k = 0; k < g.edges().size(); ++k) {
    EXPECT_EQ(r.edges()[k].from, g.edges()[k].from);
    EXPECT_EQ(r.edges()[k].to, g.edges()[k].to);
    EXPECT_EQ(r.edges()[k].count, g.edges()[k].count);
    EXPECT_EQ(r.edges()[k].demos, g.edges()[k].demos);
  }
  EXPECT_EQ(GraphToJson(r), GraphToJson(g));
  // Lookups work on the loaded graph: the start's row branches into both orders.
  const int start = r.FindNode({"a", "apart", "b"});
  ASSERT_GE(start, 0);
  ASSERT_EQ(r.Successors(start).size(), 2u);
  EXPECT_EQ(r.nodes()[r.Successors(start)[0]].triplet, (Triplet{"a", "on", "b"}));
  EXPECT_EQ(r.FindEdge(r.FindNode({"c", "on", "a"}), r.FindNode({"a", "on", "b"})), 3);
}

TEST(TemporalGraph, LoadsAFileAndNamesAMissingOne) {
  const std::string path = ::testing::TempDir() + "/temporal_graph_test.json";
  {
    std::ofstream out(path);
    out << GraphToJson(TwoOrders());
  }
  EXPECT_EQ(LoadTemporalGraph(path).nodes().size(), 3u);
  std::remove(path.c_str());
  try {
    LoadTemporalGraph(path);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(TemporalGraph, BadFilesNameTheKeyAndWhatWasExpected) {
  EXPECT_NE(ErrorOf("{nodes").find("g.json: not a temporal graph (JSON parse error"), std::string::npos);
  EXPECT_NE(ErrorOf("[]").find("g.json: key '(root)': expected an object"), std::string::npos);
  EXPECT_NE(ErrorOf(R"({"edges": []})").find("key '(root).nodes': expected a value (missing)"), std::string::npos);
  EXPECT_NE(ErrorOf(R"({"nodes": {}, "edges": []})").find("key 'nodes': expected an array"), std::string::npos);
  const std::string node = R"({"subject": "a", "relation": "on", "object": "b", "visits": 1, "starts": 1, "ends": 1})";
  EXPECT_NE(
      ErrorOf(R"({"nodes": [{"subject": "a", "relation": "on", "visits": 1, "starts": 0, "ends": 0}], "edges": []})")
          .find("key 'nodes[0].object': expected a value (missing)"),
      std::string::npos);
  EXPECT_NE(
      ErrorOf(
          R"({"nodes": [{"subject": "a", "relation": "on", "object": "b", "visits": -1, "starts": 0, "ends": 0}], "edges": []})")
          .find("key 'nodes[0].visits': expected a whole number >= 0"),
      std::string::npos);
  EXPECT_NE(ErrorOf(R"({"nodes": [)" + node + "," + node + R"(], "edges": []})")
                .find("key 'nodes[1]': expected a triplet not listed before"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"nodes": [)" + node + R"(], "edges": [{"from": 0, "to": 1, "count": 1, "demos": [0]}]})")
                .find("key 'edges[0].to': expected a node index < 1"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"nodes": [)" + node + R"(], "edges": [{"from": 0, "to": 0, "count": 0, "demos": [0]}]})")
                .find("key 'edges[0].count': expected a whole number >= 1"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"nodes": [)" + node + R"(], "edges": [{"from": 0, "to": 0, "count": 1, "demos": "x"}]})")
                .find("key 'edges[0].demos': expected an array of demo ids"),
            std::string::npos);
}

}  // namespace
}  // namespace tts::planner
