// The embedded generator on scripted relation tables (stacking, placing, the scale's three
// states) and the planner's subgoal switches, guards and relocalization.

#include "controllers/tts/planner/task_planner.h"

#include <algorithm>
#include <string>

#include <gtest/gtest.h>

namespace tts::planner {
namespace {

const std::vector<std::string> kBlocks{"gripper", "red_block", "yellow_block", "blue_block"};
const std::string kStack = "stack the blocks from bottom to top: red block, yellow block, blue block";
const std::vector<std::string> kScale{"gripper", "left_pan", "right_pan", "blue_weight", "brown_weight", "red_weight"};
const std::string kBalance = "balance the scale by placing weights in the right tray";

RelationTable Blocks(const std::vector<Triplet>& on) {
  RelationTable t;
  for (const std::string& x : kBlocks)
    for (const std::string& y : kBlocks)
      if (x != y && x != "gripper" && y != "gripper") t.Set(x, y, "apart");
  for (const Triplet& o : on) t.Set(o.subject, o.object, o.relation);
  return t;
}

RelationTable Scale(const std::string& state, const std::vector<std::string>& in_pan) {
  RelationTable t;
  t.Set("left_pan", "right_pan", state);
  for (const char* w : {"blue_weight", "brown_weight", "red_weight"})
    t.Set(w, "right_pan", std::count(in_pan.begin(), in_pan.end(), w) ? "in" : "apart");
  return t;
}

GeneratorQuery Query(const std::string& instruction, const std::vector<std::string>& nouns, RelationTable table) {
  GeneratorQuery q;
  q.instruction = ParseInstruction(instruction, nouns);
  q.nouns = nouns;
  q.table = std::move(table);
  q.candidates = ActionableTriplets(q.instruction, nouns);
  return q;
}

TEST(EmbeddedGenerator, StacksBottomUpOnlyOnASupportThatHolds) {
  auto g = MakeEmbeddedGenerator();
  GeneratorQuery q = Query(kStack, kBlocks, Blocks({}));
  EXPECT_EQ(g->Next(q).next, (Triplet{"yellow_block", "on", "red_block"}));
  q.table = Blocks({{"yellow_block", "on", "red_block"}});
  EXPECT_EQ(g->Next(q).next, (Triplet{"blue_block", "on", "yellow_block"}));
  q.table = Blocks({{"yellow_block", "on", "red_block"}, {"blue_block", "on", "yellow_block"}});
  EXPECT_FALSE(g->Next(q).next);  // the goal holds
  // The masked candidates decide: without the first step, nothing can be made now.
  q.table = Blocks({});
  q.candidates = {{"blue_block", "on", "yellow_block"}};
  EXPECT_FALSE(g->Next(q).next);
  // A block lying on the one to move: not now.
  q.candidates = ActionableTriplets(q.instruction, kBlocks);
  q.table = Blocks({{"blue_block", "on", "yellow_block"}});
  EXPECT_FALSE(g->Next(q).next);
}

TEST(EmbeddedGenerator, PlacesInInstructionOrder) {
  const std::vector<std::string> nouns{"gripper", "potato", "corn", "blue_box", "green_box"};
  auto g = MakeEmbeddedGenerator();
  GeneratorQuery q = Query("put the corn into the blue box and the potato into the green box", nouns, {});
  q.table.Set("corn", "blue_box", "apart");
  q.table.Set("potato", "green_box", "apart");
  EXPECT_EQ(g->Next(q).next, (Triplet{"corn", "in", "blue_box"}));
  q.table.Set("corn", "blue_box", "in");
  EXPECT_EQ(g->Next(q).next, (Triplet{"potato", "in", "green_box"}));
  // (x, in, B) candidates for every object and goal box.
  EXPECT_EQ(q.candidates.size(), 4u);
}

TEST(EmbeddedGenerator, BalancesFromTheScaleStateAlone) {
  auto g = MakeEmbeddedGenerator();
  // Level: nothing to do.
  EXPECT_FALSE(g->Next(Query(kBalance, kScale, Scale("level", {}))).next);
  // Left pan lower: add a weight (names break ties).
  EXPECT_EQ(g->Next(Query(kBalance, kScale, Scale("lower", {}))).next, (Triplet{"blue_weight", "in", "right_pan"}));
  // Still lower with blue in: add another.
  EXPECT_EQ(g->Next(Query(kBalance, kScale, Scale("lower", {"blue_weight"}))).next,
            (Triplet{"brown_weight", "in", "right_pan"}));
  // Blue + brown tip it the other way: take one out. {blue} was seen lower, so removing brown
  // would reach a set known to miss; removing blue reaches {brown}, not known.
  EXPECT_EQ(g->Next(Query(kBalance, kScale, Scale("higher", {"blue_weight", "brown_weight"}))).next,
            (Triplet{"blue_weight", "apart", "right_pan"}));
  // {brown} is lower: adding blue gives {blue, brown}, known higher; adding red is not known.
  EXPECT_EQ(g->Next(Query(kBalance, kScale, Scale("lower", {"brown_weight"}))).next,
            (Triplet{"red_weight", "in", "right_pan"}));
  // After Forget, what was seen no longer steers: names decide again.
  g->Forget();
  EXPECT_EQ(g->Next(Query(kBalance, kScale, Scale("lower", {"brown_weight"}))).next,
            (Triplet{"blue_weight", "in", "right_pan"}));
  // Higher with one weight in: take it out.
  EXPECT_EQ(g->Next(Query(kBalance, kScale, Scale("higher", {"red_weight"}))).next,
            (Triplet{"red_weight", "apart", "right_pan"}));
  // The scale not perceived: no decision.
  RelationTable none;
  EXPECT_FALSE(g->Next(Query(kBalance, kScale, none)).next);
}

// A stacking graph as the human videos give it: red then yellow then blue.
TemporalGraph StackGraph() {
  TemporalGraph g;
  g.AddPath({{"yellow_block", "apart", "red_block"},
             {"yellow_block", "over", "red_block"},
             {"yellow_block", "on", "red_block"},
             {"blue_block", "over", "yellow_block"},
             {"blue_block", "on", "yellow_block"}},
            0);
  return g;
}

TEST(TaskPlanner, FollowsTheGraphAndGuardsWhatItReached) {
  const TemporalGraph graph = StackGraph();
  TaskPlanner p({}, MakeEmbeddedGenerator(), &graph);
  p.Reset(kStack, kBlocks);
  std::vector<std::string> ev = p.Update(Blocks({}), 0.0);
  EXPECT_EQ(p.current_node(), "(yellow_block, apart, red_block)");
  ASSERT_TRUE(p.subgoal());
  EXPECT_EQ(*p.subgoal(), (Triplet{"yellow_block", "on", "red_block"}));
  // The row (looked through "over") offers only the yellow-on-red step from the start, plus
  // nothing else the graph knows.
  EXPECT_EQ(p.Candidates(), (std::vector<Triplet>{{"yellow_block", "on", "red_block"}}));
  // Not yet perceived: keeps pursuing it.
  ev = p.Update(Blocks({}), 0.3);
  EXPECT_TRUE(ev.empty());
  ev = p.Update(Blocks({{"yellow_block", "on", "red_block"}}), 0.6);
  EXPECT_EQ(ev.front(), "subgoal reached: (yellow_block, on, red_block)");
  EXPECT_EQ(p.guards(), (std::vector<Triplet>{{"yellow_block", "on", "red_block"}}));
  EXPECT_EQ(p.current_node(), "(yellow_block, on, red_block)");
  ASSERT_TRUE(p.subgoal());
  EXPECT_EQ(*p.subgoal(), (Triplet{"blue_block", "on", "yellow_block"}));

  // Someone knocks yellow off red while blue is being carried: the guard is violated; the
  // planner relocalizes to the node consistent with the table and replans yellow on red.
  ev = p.Update(Blocks({}), 1.0);
  ASSERT_GE(ev.size(), 4u);
  EXPECT_EQ(ev[0], "guard violated: (yellow_block, on, red_block) now (yellow_block, apart, red_block)");
  EXPECT_EQ(ev[1], "subgoal (blue_block, on, yellow_block) dropped");
  EXPECT_EQ(ev[2], "relocalize (guard violated): at (yellow_block, apart, red_block)");
  EXPECT_EQ(ev[3], "replan");
  EXPECT_EQ(p.replans(), 1);
  EXPECT_TRUE(p.guards().empty());
  ASSERT_TRUE(p.subgoal());
  EXPECT_EQ(*p.subgoal(), (Triplet{"yellow_block", "on", "red_block"}));

  p.Update(Blocks({{"yellow_block", "on", "red_block"}}), 2.0);
  p.Update(Blocks({{"yellow_block", "on", "red_block"}, {"blue_block", "on", "yellow_block"}}), 3.0);
  EXPECT_TRUE(p.goal_perceived());
  EXPECT_FALSE(p.subgoal());
  // A pair not perceived at a check is no violation.
  RelationTable partial = Blocks({{"yellow_block", "on", "red_block"}, {"blue_block", "on", "yellow_block"}});
  RelationTable without;
  for (const auto& [pair, r] : partial.pairs())
    if (pair.first != "blue_block") without.Set(pair.first, pair.second, r);
  EXPECT_TRUE(p.Update(without, 3.3).empty());
}

TEST(TaskPlanner, WithPlacedAfterReleaseAPlacementWaitsForTheOpenHand) {
  const TemporalGraph graph = StackGraph();
  PlannerOptions o;
  o.placed_after_release = true;
  TaskPlanner p(o, MakeEmbeddedGenerator(), &graph);
  p.Reset(kStack, kBlocks);
  p.Update(Blocks({}), 0.0);
  ASSERT_TRUE(p.subgoal());
  // Yellow perceived on red while the hand is still closed on it: not reached yet, said once.
  const RelationTable on = Blocks({{"yellow_block", "on", "red_block"}});
  std::vector<std::string> ev = p.Update(on, 0.3, /*hand_open=*/false);
  EXPECT_EQ(ev, (std::vector<std::string>{"subgoal (yellow_block, on, red_block) perceived; waiting for the release"}));
  EXPECT_TRUE(p.Update(on, 0.6, false).empty());
  EXPECT_EQ(*p.subgoal(), (Triplet{"yellow_block", "on", "red_block"}));
  // Released: reached, the next subgoal issued.
  ev = p.Update(on, 0.9, true);
  EXPECT_EQ(ev.front(), "subgoal reached: (yellow_block, on, red_block)");
  EXPECT_EQ(*p.subgoal(), (Triplet{"blue_block", "on", "yellow_block"}));
  // The whole goal perceived with the hand closed: it does not hold yet.
  const RelationTable done = Blocks({{"yellow_block", "on", "red_block"}, {"blue_block", "on", "yellow_block"}});
  p.Update(done, 1.2, false);
  EXPECT_FALSE(p.goal_perceived());
  p.Update(done, 1.5, true);
  EXPECT_TRUE(p.goal_perceived());
  // Without the option the hand is not read.
  TaskPlanner q({}, MakeEmbeddedGenerator(), &graph);
  q.Reset(kStack, kBlocks);
  q.Update(Blocks({}), 0.0);
  EXPECT_EQ(q.Update(on, 0.3, false).front(), "subgoal reached: (yellow_block, on, red_block)");
}

TEST(TaskPlanner, AGuardWithConfirmChecksIgnoresAShortFalseReading) {
  const TemporalGraph graph = StackGraph();
  PlannerOptions o;
  o.guard_confirm_checks = 3;
  TaskPlanner p(o, MakeEmbeddedGenerator(), &graph);
  p.Reset(kStack, kBlocks);
  p.Update(Blocks({}), 0.0);
  const RelationTable on = Blocks({{"yellow_block", "on", "red_block"}});
  p.Update(on, 0.3);
  ASSERT_EQ(p.guards(), (std::vector<Triplet>{{"yellow_block", "on", "red_block"}}));
  // Two checks read it apart, then on again: no violation.
  EXPECT_TRUE(p.Update(Blocks({}), 0.6).empty());
  EXPECT_TRUE(p.Update(Blocks({}), 0.9).empty());
  EXPECT_TRUE(p.Update(on, 1.2).empty());
  EXPECT_EQ(p.replans(), 0);
  // Three in a row (a check not perceiving the pair in between counts neither way): violated.
  p.Update(Blocks({}), 1.5);
  p.Update(Blocks({}), 1.8);
  p.Update(RelationTable(), 2.1);
  EXPECT_EQ(p.replans(), 0);
  const std::vector<std::string> ev = p.Update(Blocks({}), 2.4);
  ASSERT_FALSE(ev.empty());
  EXPECT_EQ(ev.front(), "guard violated: (yellow_block, on, red_block) now (yellow_block, apart, red_block)");
  EXPECT_EQ(p.replans(), 1);
}

TEST(TaskPlanner, WidensWhenTheGraphRowHasNoWayForward) {
  // The unseen order blue, red, yellow: the graph (red, yellow, blue) never put red on blue.
  const TemporalGraph graph = StackGraph();
  TaskPlanner p({}, MakeEmbeddedGenerator(), &graph);
  p.Reset("stack the blocks from bottom to top: blue block, red block, yellow block", kBlocks);
  const std::vector<std::string> ev = p.Update(Blocks({}), 0.0);
  ASSERT_TRUE(p.subgoal());
  EXPECT_EQ(*p.subgoal(), (Triplet{"red_block", "on", "blue_block"}));
  EXPECT_EQ(p.widenings(), 1);
  EXPECT_NE(std::find_if(ev.begin(), ev.end(),
                         [](const std::string& e) { return e.find("offers no way forward") != std::string::npos; }),
            ev.end());
}

TEST(TaskPlanner, BalancingWaitsForTheScaleToSettleAndReplansWhenLevelIsLost) {
  PlannerOptions o;
  o.use_graph = false;
  o.settle_s = 2.0;
  TaskPlanner p(o, MakeEmbeddedGenerator(), nullptr);
  p.Reset(kBalance, kScale);
  p.Update(Scale("lower", {}), 0.0);
  EXPECT_FALSE(p.subgoal());  // not settled yet
  p.Update(Scale("lower", {}), 2.0);
  ASSERT_TRUE(p.subgoal());
  EXPECT_EQ(*p.subgoal(), (Triplet{"blue_weight", "in", "right_pan"}));
  p.Update(Scale("lower", {"blue_weight"}), 4.0);  // reached; the settling clock restarts
  EXPECT_FALSE(p.subgoal());
  p.Update(Scale("level", {"blue_weight"}), 5.0);
  EXPECT_TRUE(p.goal_perceived());
  // Frogs taken away: the left pan rises. The goal's guard catches it; after settling the
  // planner takes the weight out.
  const std::vector<std::string> ev = p.Update(Scale("higher", {"blue_weight"}), 6.0);
  EXPECT_EQ(ev.front(), "guard violated: (left_pan, level, right_pan) now (left_pan, higher, right_pan)");
  EXPECT_FALSE(p.subgoal());
  p.Update(Scale("higher", {"blue_weight"}), 8.0);
  ASSERT_TRUE(p.subgoal());
  EXPECT_EQ(*p.subgoal(), (Triplet{"blue_weight", "apart", "right_pan"}));
}

}  // namespace
}  // namespace tts::planner
