// The failure taxonomy from traces: each rule of metrics/stage_taxonomy.h on a small trace
// written here, the per-subgoal outcomes, and a broken trace named with its line.

#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include <gtest/gtest.h>

#include "metrics/stage_taxonomy.h"

namespace tts::metrics {
namespace {

namespace fs = std::filesystem;

class StageTaxonomy : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("tts_stage_taxonomy_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "tts" / "ss_seen");
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A trace: the start (two blocks apart), then `body` lines, then the outcome.
  std::string Write(const std::string& name, const std::string& body, const std::string& outcome = "time_limit") {
    const fs::path p = dir_ / "tts" / "ss_seen" / (name + ".trace.jsonl");
    std::ofstream f(p);
    f << R"({"t":0,"type":"episode_start","relations":[["a","apart","b"],["gripper","not_grasped","a"]]})" << "\n"
      << body << R"({"t":90,"type":"outcome","outcome":")" << outcome << R"(","success":)"
      << (outcome == "success" ? "true" : "false") << R"(,"reason":"x"})" << "\n";
    return p.string();
  }
  static std::string Subgoal(double t, const std::string& x, const std::string& r, const std::string& y) {
    std::ostringstream s;
    s << R"({"t":)" << t << R"(,"type":"subgoal","triplet":[")" << x << R"(",")" << r << R"(",")" << y << "\"]}\n";
    return s.str();
  }
  static std::string Change(double t, const std::string& from, const std::string& to) {
    std::ostringstream s;
    s << R"({"t":)" << t << R"(,"type":"relations","changes":[{"from":")" << from << R"(","to":")" << to << "\"}]}\n";
    return s.str();
  }
  fs::path dir_;
};

// How the hand closed on the subject that it never grasped, from the harness's grasp_start lines
// (the TCP's offset from its centre in the TCP frame, z towards the fingertips).
TEST_F(StageTaxonomy, AGraspThatMissedSaysHow) {
  const std::string sg = Subgoal(0, "a", "on", "b") + Change(5, "(gripper, not_grasped, a)", "(gripper, over, a)");
  auto closed = [&](const std::string& object, const std::string& offset, double yaw) {
    std::ostringstream s;
    s << R"({"t":6,"type":"grasp_start","object":")" << object << R"(","offset_mm":)" << offset
      << R"(,"yaw_deg":)" << yaw << R"(,"width_mm":0})" << "\n";
    return s.str();
  };
  auto detail = [&](const std::string& body) { return AttributeStages(Write("g", sg + body)).detail; };
  EXPECT_EQ(detail(closed("a", "[-3.4,0.6,-37.1]", 1.9)), "over the subject, never grasped it (closed above it)");
  EXPECT_EQ(detail(closed("a", "[12,14,-2]", 0)), "over the subject, never grasped it (closed beside it)");
  EXPECT_EQ(detail(closed("a", "[1,1,0]", 30)), "over the subject, never grasped it (closed turned against its sides)");
  EXPECT_EQ(detail(closed("a", "[1,1,0]", 5)), "over the subject, never grasped it (closed on it, lost it)");
  // A grasp of another object is not one of the subject.
  EXPECT_EQ(detail(closed("b", "[1,1,0]", 5)), "over the subject, never grasped it (never closed on it)");
}

TEST_F(StageTaxonomy, EachRule) {
  const std::string sg = Subgoal(0, "a", "on", "b");
  EXPECT_EQ(AttributeStages(Write("none", "")).stage, "planner");
  EXPECT_EQ(AttributeStages(Write("notreached", sg)).detail, "the subject not reached");
  const auto over = Change(5, "(gripper, not_grasped, a)", "(gripper, over, a)");
  EXPECT_EQ(AttributeStages(Write("over", sg + over)).stage, "grasp");
  EXPECT_EQ(AttributeStages(Write("over", sg + over)).detail, "over the subject, never grasped it (never closed on it)");
  const auto grasp = Change(6, "(gripper, over, a)", "(gripper, grasped, a)");
  EXPECT_EQ(AttributeStages(Write("carry", sg + over + grasp)).stage, "time-out");
  const auto drop = Change(9, "(gripper, grasped, a)", "(gripper, not_grasped, a)");
  EXPECT_EQ(AttributeStages(Write("drop", sg + over + grasp + drop)).detail, "the subject released off target");
  // The subgoal held from t = 10 to the end and nothing moved on: a missed change.
  const auto on = Change(10, "(a, apart, b)", "(a, on, b)");
  const EpisodeStages missed = AttributeStages(Write("missed", sg + over + grasp + drop + on));
  EXPECT_EQ(missed.stage, "relation");
  ASSERT_EQ(missed.subgoals.size(), 1u);
  EXPECT_TRUE(missed.subgoals[0].achieved);
  // Moved on from a subgoal that never held.
  const EpisodeStages false_change = AttributeStages(Write("false", sg + Subgoal(20, "b", "on", "a")));
  EXPECT_EQ(false_change.stage, "relation");
  EXPECT_EQ(false_change.detail, "moved on from a subgoal that did not hold");
  // Unseen for most of the subgoal's time.
  const std::string unseen = R"({"t":1,"type":"controller_event","event":"perception: (a, on, b): b not perceived in either view"})" "\n";
  EXPECT_EQ(AttributeStages(Write("unseen", sg + unseen)).stage, "perception");
  // Giving up for another reason than the planner's is judged by the subgoal's state.
  EXPECT_EQ(AttributeStages(Write("gaveup", sg, "declared_failure")).stage, "policy");
  const EpisodeStages ok = AttributeStages(Write("ok", sg + on, "success"));
  EXPECT_TRUE(ok.success);
  EXPECT_EQ(ok.stage, "");

  const StageTable table = BuildStageTable(dir_.string());
  EXPECT_EQ(table.traces, 10);
  const auto cell = std::make_pair(std::string("tts"), std::string("ss_seen"));
  EXPECT_EQ(table.stages.at(cell).at("success"), 1);
  EXPECT_EQ(table.stages.at(cell).at("relation"), 2);
  std::ostringstream md;
  WriteStageTable(table, md);
  EXPECT_NE(md.str().find("| tts | ss_seen |"), std::string::npos) << md.str();
}

TEST_F(StageTaxonomy, ABrokenTraceIsNamedWithItsLine) {
  const fs::path p = dir_ / "tts" / "ss_seen" / "bad.trace.jsonl";
  std::ofstream(p) << "{\"t\":0,\"type\":\"episode_start\"}\nnot json\n";
  try {
    AttributeStages(p.string());
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.trace.jsonl: line 2"), std::string::npos) << e.what();
  }
  std::ofstream(p) << "{\"t\":0,\"type\":\"episode_start\"}\n";
  EXPECT_THROW(AttributeStages(p.string()), std::runtime_error);
}

}  // namespace
}  // namespace tts::metrics
