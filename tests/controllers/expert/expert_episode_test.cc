// The expert end to end in the simulator: one seed each of ss_seen and dpp_perturbed (which
// includes dpp_seen's task plus the snatch perturbation) and dsb_perturbed must succeed, and
// the same seed must give the same trace. The same with the human hand and the human style
// on ss_seen and dpp_seen.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/config/data_path.h"
#include "controllers/expert/expert_controller.h"
#include "harness/episode/episode_runner.h"
#include "scenarios/scenario_spec.h"

namespace tts::controllers::expert {
namespace {

scenarios::ScenarioSpec Load(const std::string& setting) {
  return scenarios::LoadScenario(config::ResolveDataPath("scenarios/settings/" + setting + ".yaml"));
}

std::string Slurp(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

metrics::ResultRecord RunExpert(const std::string& setting, int episode, const std::string& trace = "") {
  const scenarios::ScenarioSpec spec = Load(setting);
  ExpertController expert;
  episode::RunOptions options;
  options.trace_path = trace;
  options.episode_index = episode;
  return episode::RunEpisode(spec, spec.EpisodeSeed(episode), &expert, options);
}

// The demonstrator of human videos: the human style driving the human hand.
metrics::ResultRecord RunHuman(const std::string& setting, int episode, const std::string& trace = "") {
  const scenarios::ScenarioSpec spec = Load(setting);
  ExpertOptions o;
  o.human_style = true;
  ExpertController expert(o);
  episode::RunOptions options;
  options.trace_path = trace;
  options.episode_index = episode;
  options.embodiment = rig::Embodiment::kHuman;
  return episode::RunEpisode(spec, spec.EpisodeSeed(episode), &expert, options);
}

TEST(ExpertEpisodeTest, DeclaresItselfPrivileged) {
  EXPECT_TRUE(ExpertController().specs().privileged);
  EXPECT_EQ(ExpertController().specs().name, "expert");
}

TEST(ExpertEpisodeTest, StacksTheBlocks) {
  const std::string trace = (std::filesystem::temp_directory_path() / "expert_ss_seen.jsonl").string();
  const metrics::ResultRecord r = RunExpert("ss_seen", 0, trace);
  EXPECT_TRUE(r.success) << r.failure_reason;
  EXPECT_TRUE(r.privileged);
  // The harness's grasp_start lines (harness/episode/grasp_probe.h): the expert closes with the
  // TCP at each block's centre, the hand square to its sides.
  std::istringstream lines(Slurp(trace));
  int grasps = 0;
  for (std::string line; std::getline(lines, line);) {
    const auto j = nlohmann::json::parse(line);
    if (j.value("type", "") != "grasp_start" || j.value("object", "").find("block") == std::string::npos) continue;
    ++grasps;
    const auto& o = j.at("offset_mm");
    EXPECT_LT(std::hypot(o[0].get<double>(), o[1].get<double>(), o[2].get<double>()), 5.0) << line;
    EXPECT_LT(std::abs(j.at("yaw_deg").get<double>()), 5.0) << line;
  }
  EXPECT_EQ(grasps, 2);  // the two blocks stacked
}

TEST(ExpertEpisodeTest, PutsObjectsIntoBoxes) {
  const metrics::ResultRecord r = RunExpert("dpp_seen", 0);
  EXPECT_TRUE(r.success) << r.failure_reason;
}

TEST(ExpertEpisodeTest, RegraspsAfterTheTargetIsTakenOutOfTheGripper) {
  const std::string trace = (std::filesystem::temp_directory_path() / "expert_dpp_perturbed.jsonl").string();
  const metrics::ResultRecord r = RunExpert("dpp_perturbed", 0, trace);
  EXPECT_TRUE(r.success) << r.failure_reason;
  const std::string text = Slurp(trace);
  EXPECT_NE(text.find("took"), std::string::npos) << "the perturbation did not fire";
  EXPECT_NE(text.find("replan"), std::string::npos) << "the expert did not notice";
  std::filesystem::remove(trace);
}

TEST(ExpertEpisodeTest, BalancesTheScaleAndReplansAfterFrogsChange) {
  const std::string trace = (std::filesystem::temp_directory_path() / "expert_dsb_perturbed.jsonl").string();
  const metrics::ResultRecord r = RunExpert("dsb_perturbed", 5, trace);  // frogs removed, then added
  EXPECT_TRUE(r.success) << r.failure_reason;
  const std::string text = Slurp(trace);
  EXPECT_NE(text.find("take "), std::string::npos) << "expected a weight to come back out";
  std::filesystem::remove(trace);
}

TEST(ExpertEpisodeTest, SameSeedSameTrace) {
  const auto dir = std::filesystem::temp_directory_path();
  const std::string a = (dir / "expert_same_a.jsonl").string(), b = (dir / "expert_same_b.jsonl").string();
  RunExpert("ss_seen", 1, a);
  RunExpert("ss_seen", 1, b);
  // Traces carry wall-clock fields nowhere but the outcome line's neighbours; compare events.
  EXPECT_EQ(Slurp(a), Slurp(b));
  std::filesystem::remove(a);
  std::filesystem::remove(b);
}

TEST(ExpertEpisodeTest, HumanHandStacksTheBlocks) {
  const metrics::ResultRecord r = RunHuman("ss_seen", 0);
  EXPECT_TRUE(r.success) << r.failure_reason;
}

TEST(ExpertEpisodeTest, HumanHandPutsObjectsIntoBoxes) {
  const metrics::ResultRecord r = RunHuman("dpp_seen", 0);
  EXPECT_TRUE(r.success) << r.failure_reason;
}

TEST(ExpertEpisodeTest, HumanStyleSameSeedSameTraceOtherSeedOtherMotion) {
  const auto dir = std::filesystem::temp_directory_path();
  const std::string a = (dir / "human_same_a.jsonl").string(), b = (dir / "human_same_b.jsonl").string(),
                    robot = (dir / "human_same_robot.jsonl").string();
  RunHuman("ss_seen", 1, a);
  RunHuman("ss_seen", 1, b);
  RunExpert("ss_seen", 1, robot);
  EXPECT_EQ(Slurp(a), Slurp(b));
  EXPECT_NE(Slurp(a), Slurp(robot)) << "the human style changes the timing of the same task";
  for (const std::string& f : {a, b, robot}) std::filesystem::remove(f);
}

// Issue 8: every perturbation of a perturbed setting is realized in full on every drawn
// episode. 50 seeds of each (the evaluation's first 50), the expert driving; each record must
// list every perturbation of the scenario as "full".
class PerturbedSettingTest : public ::testing::TestWithParam<const char*> {};

TEST_P(PerturbedSettingTest, EveryPerturbationIsRealizedInFullOver50Seeds) {
  const scenarios::ScenarioSpec spec = Load(GetParam());
  ASSERT_FALSE(spec.perturbations.empty());
  int full = 0;
  for (int episode = 0; episode < 50; ++episode) {
    const metrics::ResultRecord r = RunExpert(GetParam(), episode);
    ASSERT_EQ(r.perturbations.size(), spec.perturbations.size());
    bool all = true;
    for (const metrics::PerturbationRecord& p : r.perturbations) {
      EXPECT_EQ(p.realized, "full") << GetParam() << " seed " << r.seed << ": " << p.name << " fired " << p.firings
                                    << "/" << p.expected_firings << (p.what.empty() ? "" : ": " + p.what.back());
      all = all && p.realized == "full";
    }
    EXPECT_TRUE(r.success) << GetParam() << " seed " << r.seed << ": " << r.failure_reason;
    full += all;
  }
  EXPECT_EQ(full, 50);
}

INSTANTIATE_TEST_SUITE_P(Perturbed, PerturbedSettingTest, ::testing::Values("dsb_perturbed", "dpp_perturbed"));

}  // namespace
}  // namespace tts::controllers::expert
