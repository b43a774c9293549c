// tts sweep compare: a planted regression is flagged and two runs of the same controller on
// other seeds are not, on recorded merged sweeps (tests/data/sweeps, made by the commands in
// its README) and on small constructed ones for the edges.

#include "harness/eval/sweep_compare.h"

#include <fstream>

#include <gtest/gtest.h>

#include "common/config/data_path.h"
#include "metrics/wilson.h"
#include "tests/support/cli_run.h"

namespace tts::eval {
namespace {

using nlohmann::ordered_json;

ordered_json Cell(const std::string& label, const std::string& setting, int successes, int n, double rtf = 2.0,
                  double task_s = 20.0, int missing = 0) {
  const metrics::Interval w = metrics::Wilson(successes, n);
  ordered_json m = ordered_json::array();
  for (int i = 0; i < missing; ++i) m.push_back("ep" + std::to_string(i));
  return {{"label", label},
          {"setting", setting},
          {"n", n},
          {"successes", successes},
          {"wilson_low", w.low},
          {"wilson_high", w.high},
          {"missing", m},
          {"median_success_sim_time_s", task_s},
          {"speed", {{"median_real_time_factor", rtf}, {"modelled_compute_per_sim_s", 0.0}}}};
}

ordered_json Merged(std::vector<ordered_json> cells) {
  ordered_json m;
  m["cells"] = cells;
  return m;
}

TEST(SweepCompare, FlagsOnlySignificantDrops) {
  const Comparison c =
      CompareSweeps(Merged({Cell("a", "s1", 5, 20), Cell("a", "s2", 12, 20), Cell("a", "s3", 20, 20)}),
                    Merged({Cell("a", "s1", 18, 20), Cell("a", "s2", 14, 20), Cell("a", "s3", 10, 20)}), {});
  ASSERT_EQ(c.json["cells"].size(), 3u);
  EXPECT_TRUE(c.json["cells"][0]["drop"].get<bool>());   // 5/20 vs 18/20
  EXPECT_FALSE(c.json["cells"][1]["drop"].get<bool>());  // 12/20 vs 14/20: noise
  EXPECT_FALSE(c.json["cells"][2]["drop"].get<bool>());  // a rise is never a drop
  EXPECT_EQ(c.exit_code, kCompareRegression);
  EXPECT_NE(c.markdown.find("**DROP**"), std::string::npos);
}

TEST(SweepCompare, HolmMakesManyCellsHarderToFlag) {
  // p of 9/20 vs 16/20 is ~0.02: flagged alone, not among 10 cells.
  EXPECT_EQ(CompareSweeps(Merged({Cell("a", "s", 9, 20)}), Merged({Cell("a", "s", 16, 20)}), {}).exit_code,
            kCompareRegression);
  std::vector<ordered_json> now{Cell("a", "s", 9, 20)}, base{Cell("a", "s", 16, 20)};
  for (int i = 0; i < 9; ++i) {
    now.push_back(Cell("b", std::to_string(i), 10, 20));
    base.push_back(Cell("b", std::to_string(i), 10, 20));
  }
  EXPECT_EQ(CompareSweeps(Merged(now), Merged(base), {}).exit_code, kCompareOk);
}

TEST(SweepCompare, SpeedAndMissingEpisodes) {
  const Comparison slow =
      CompareSweeps(Merged({Cell("a", "s", 20, 20, 2.0, 30.0)}), Merged({Cell("a", "s", 20, 20, 2.0, 20.0)}), {});
  EXPECT_EQ(slow.exit_code, kCompareRegression);
  EXPECT_NE(slow.markdown.find("time to success"), std::string::npos);
  EXPECT_EQ(CompareSweeps(Merged({Cell("a", "s", 20, 20, 1.0)}), Merged({Cell("a", "s", 20, 20, 2.0)}), {}).exit_code,
            kCompareRegression);
  EXPECT_EQ(CompareSweeps(Merged({Cell("a", "s", 20, 20, 1.9, 21.0)}), Merged({Cell("a", "s", 20, 20, 2.0, 20.0)}), {})
                .exit_code,
            kCompareOk);
  EXPECT_EQ(
      CompareSweeps(Merged({Cell("a", "s", 18, 18, 2.0, 20.0, 2)}), Merged({Cell("a", "s", 20, 20)}), {}).exit_code,
      kCompareIncomplete);
}

TEST(SweepCompare, RefusesWhatIsNotAMergedSweep) {
  EXPECT_THROW(CompareSweeps(ordered_json::object(), Merged({}), {}), std::runtime_error);
  ordered_json cell = Cell("a", "s", 1, 2);
  cell["successes"] = 3;
  ordered_json bad = Merged({cell});
  EXPECT_THROW(CompareSweeps(bad, Merged({}), {}), std::runtime_error);
}

std::string Recorded(const std::string& name) { return config::ResolveDataPath("tests/data/sweeps/" + name); }

// Recorded: the expert at n = 20 on two settings (seeds 0-19), the same on seeds 20-39, and a
// planted regression (a config that lowers success and slows the expert down).
TEST(SweepCompareRecorded, OtherSeedsOfTheSameControllerAreNotFlagged) {
  const testing::CliRun r =
      testing::Tts("sweep compare " + Recorded("expert_seeds_20_39") + " " + Recorded("expert_seeds_0_19") +
                   " --report " + ::testing::TempDir() + "/cmp_same");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  std::ifstream f(::testing::TempDir() + "/cmp_same.json");
  const ordered_json j = ordered_json::parse(f);
  EXPECT_EQ(j["drops"], 0);
  EXPECT_EQ(j["cells"].size(), 2u);
}

TEST(SweepCompareRecorded, ThePlantedRegressionIsFlagged) {
  const testing::CliRun r =
      testing::Tts("sweep compare " + Recorded("expert_planted") + " " + Recorded("expert_seeds_0_19") + " --report " +
                   ::testing::TempDir() + "/cmp_planted");
  EXPECT_EQ(r.exit_code, kCompareRegression) << r.out;
  std::ifstream f(::testing::TempDir() + "/cmp_planted.json");
  const ordered_json j = ordered_json::parse(f);
  EXPECT_EQ(j["drops"], 2);  // 0/20 and 14/20 against 20/20 and 20/20
  std::ifstream csv(::testing::TempDir() + "/cmp_planted.csv");
  EXPECT_TRUE(csv.good());
}

TEST(SweepCompareRecorded, BadInputIsExitCode2) {
  const testing::CliRun r = testing::Tts("sweep compare /tmp " + Recorded("expert_seeds_0_19"));
  EXPECT_EQ(r.exit_code, 2) << r.out;
}

}  // namespace
}  // namespace tts::eval
