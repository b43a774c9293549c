// The triplet-transition graph of demos: paths, merged edges with counts, branches from
// different execution orders, the DOT text, and clear errors on bad files.

#include "harness/inspect/transition_graph.h"

#include <algorithm>

#include <gtest/gtest.h>

#include "harness/inspect/dataset_input.h"
#include "harness/inspect/graph_dot.h"
#include "tests/harness/inspect/synthetic_dataset.h"

namespace tts::inspect {
namespace {

using testing::PlaceTransitions;

const Triplet kFreeRed{"gripper", "not_grasped", "red_block"}, kHoldRed{"gripper", "grasped", "red_block"},
    kRedOn{"red_block", "on", "plate"}, kFreeGreen{"gripper", "not_grasped", "green_block"},
    kHoldGreen{"gripper", "grasped", "green_block"}, kGreenOn{"green_block", "on", "plate"};

TEST(ExecutionPath, StartsAtThePreconditionAndFollowsEachResult) {
  const std::vector<Triplet> path = ExecutionPath(PlaceTransitions("red_block", "green_block"));
  const std::vector<Triplet> want = {kFreeRed, kHoldRed, kRedOn, kFreeRed, kHoldGreen, kGreenOn, kFreeGreen};
  EXPECT_EQ(path, want);
  EXPECT_TRUE(ExecutionPath({}).empty());
}

TEST(ExecutionPath, OrdersByChangeFrameNotStoredOrder) {
  std::vector<dataset::Transition> t = PlaceTransitions("red_block", "");
  std::swap(t[0], t[2]);
  const std::vector<Triplet> want = {kFreeRed, kHoldRed, kRedOn, kFreeRed};
  EXPECT_EQ(ExecutionPath(t), want);
}

// The synthetic file's demos: red then green; green then red; red only; none.
TransitionGraph FourDemos() {
  return BuildTransitionGraph(
      std::vector<std::vector<dataset::Transition>>{PlaceTransitions("red_block", "green_block"),
                                                    PlaceTransitions("green_block", "red_block"),
                                                    PlaceTransitions("red_block", ""),
                                                    {}});
}

TEST(TransitionGraph, MergesEdgesAndCountsThem) {
  const TransitionGraph g = FourDemos();
  EXPECT_EQ(g.paths(), 3);
  EXPECT_EQ(g.empty_paths(), 1);
  ASSERT_EQ(g.nodes().size(), 6u);
  ASSERT_EQ(g.edges().size(), 8u);
  struct Want {
    Triplet from, to;
    int count;
    std::vector<int> demos;
  };
  const std::vector<Want> want = {{kFreeRed, kHoldRed, 2, {0, 2}},   {kHoldRed, kRedOn, 3, {0, 1, 2}},
                                  {kRedOn, kFreeRed, 3, {0, 1, 2}},  {kFreeRed, kHoldGreen, 1, {0}},
                                  {kHoldGreen, kGreenOn, 2, {0, 1}}, {kGreenOn, kFreeGreen, 2, {0, 1}},
                                  {kFreeGreen, kHoldGreen, 1, {1}},  {kFreeGreen, kHoldRed, 1, {1}}};
  for (const Want& w : want) {
    const int e = g.FindEdge(g.FindNode(w.from), g.FindNode(w.to));
    ASSERT_GE(e, 0) << w.from.ToString() << " -> " << w.to.ToString();
    EXPECT_EQ(g.edges()[e].count, w.count) << w.from.ToString() << " -> " << w.to.ToString();
    EXPECT_EQ(g.edges()[e].demos, w.demos) << w.from.ToString() << " -> " << w.to.ToString();
  }
  EXPECT_EQ(g.max_edge_count(), 3);
  const TransitionGraph::Node& free_red = g.nodes()[g.FindNode(kFreeRed)];
  EXPECT_EQ(free_red.visits, 5);  // twice in demo 0, once in 1, twice in 2
  EXPECT_EQ(free_red.starts, 2);
  EXPECT_EQ(free_red.ends, 2);
  EXPECT_EQ(g.nodes()[g.FindNode(kFreeGreen)].starts, 1);
  EXPECT_EQ(g.nodes()[g.FindNode(kFreeGreen)].ends, 1);
  EXPECT_EQ(g.FindNode({"plate", "on", "red_block"}), -1);
  EXPECT_EQ(g.FindEdge(g.FindNode(kRedOn), g.FindNode(kGreenOn)), -1);
  EXPECT_EQ(g.StartNodes(), (std::vector<int>{g.FindNode(kFreeRed), g.FindNode(kFreeGreen)}));
}

TEST(TransitionGraph, ADifferentOrderAddsABranch) {
  // Red then green alone branches only where the second block starts (after releasing red).
  TransitionGraph one;
  one.AddPath(ExecutionPath(PlaceTransitions("red_block", "green_block")), 0);
  EXPECT_EQ(one.BranchNodes(), std::vector<int>{one.FindNode(kFreeRed)});
  // Green first adds a second successor to (gripper, not_grasped, green_block).
  const TransitionGraph g = FourDemos();
  const int free_green = g.FindNode(kFreeGreen);
  EXPECT_EQ(g.BranchNodes(), (std::vector<int>{g.FindNode(kFreeRed), free_green}));
  std::vector<Triplet> next;
  for (int e : g.nodes()[free_green].out) next.push_back(g.nodes()[g.edges()[e].to].triplet);
  EXPECT_EQ(next, (std::vector<Triplet>{kHoldGreen, kHoldRed}));
}

TEST(GraphDot, HasTheNodesEdgesCountsAndStartMarks) {
  const TransitionGraph g = FourDemos();
  DotOptions o;
  o.title = "synthetic \"4\" demos";
  const std::string dot = ToDot(g, o);
  EXPECT_EQ(dot.rfind("digraph transitions {", 0), 0u) << dot;
  EXPECT_NE(dot.find("label=\"synthetic \\\"4\\\" demos\""), std::string::npos) << dot;
  const auto node = [&](const Triplet& t) { return "n" + std::to_string(g.FindNode(t)); };
  EXPECT_NE(
      dot.find(node(kFreeRed) + " [label=\"gripper not_grasped red_block\", shape=box, style=bold, peripheries=2]"),
      std::string::npos)
      << dot;
  EXPECT_NE(dot.find(node(kRedOn) + " [label=\"red_block on plate\", shape=ellipse]"), std::string::npos) << dot;
  EXPECT_NE(dot.find(node(kHoldRed) + " -> " + node(kRedOn) + " [label=\"3\", penwidth=5.00]"), std::string::npos)
      << dot;
  EXPECT_NE(dot.find(node(kFreeGreen) + " -> " + node(kHoldRed) + " [label=\"1\", penwidth=2.33]"), std::string::npos)
      << dot;
  EXPECT_EQ(std::count(dot.begin(), dot.end(), '>'), 8) << dot;  // one "->" per edge
}

TEST(LoadTransitionGraph, ReadsTheDemosOfAFile) {
  const auto p = testing::WriteSyntheticDataset("graph.h5");
  const TransitionGraph g = LoadTransitionGraph(p.string());
  EXPECT_EQ(g.paths(), 3);
  EXPECT_EQ(g.empty_paths(), 1);
  EXPECT_EQ(g.nodes().size(), 6u);
  EXPECT_EQ(g.edges().size(), 8u);
  EXPECT_EQ(ToDot(g), ToDot(FourDemos()));
}

TEST(LoadTransitionGraph, CanLeaveOutTheGrippersOwnTransitions) {
  const auto p = testing::WriteSyntheticDataset("graph_objects.h5");
  GraphFilter filter;
  filter.drop_gripper = true;
  const TransitionGraph g = LoadTransitionGraph(p.string(), filter);
  ASSERT_FALSE(g.nodes().empty());
  for (const TransitionGraph::Node& n : g.nodes()) {
    EXPECT_NE(n.triplet.subject, "gripper");
    EXPECT_NE(n.triplet.object, "gripper");
  }
  EXPECT_LT(g.nodes().size(), LoadTransitionGraph(p.string()).nodes().size());
}

void ExpectInputError(const std::filesystem::path& p) {
  try {
    LoadTransitionGraph(p.string());
    ADD_FAILURE() << "no error on " << p;
  } catch (const DatasetInputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(p.string()), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

TEST(LoadTransitionGraph, BadFilesAreInputErrorsNamingTheFile) {
  ExpectInputError(testing::TempPath("missing.h5"));
  ExpectInputError(testing::NotHdf5("not_hdf5.h5"));
  ExpectInputError(testing::TruncatedCopy(testing::WriteSyntheticDataset("graph_good.h5"), "graph_cut.h5"));
}

}  // namespace
}  // namespace tts::inspect
