#include "metrics/markdown_writer.h"

#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/metrics/metrics_test_util.h"

namespace tts::metrics {
namespace {

using testing::HandMadeRecords;
using testing::MakeRecord;

std::string Render(const Table1& t) {
  std::ostringstream out;
  MarkdownWriter().Write(t, out);
  return out.str();
}

bool Contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(MarkdownWriter, CellText) {
  Table1Cell cell;
  cell.successes = 11;
  cell.n = 14;
  cell.rate = 11.0 / 14.0;
  cell.ci = Wilson(11, 14);
  EXPECT_EQ(MarkdownCell(cell), "78.6% (11/14) [52.4–92.4]");
  EXPECT_EQ(MarkdownCell(Table1Cell{}), "—");
}

TEST(MarkdownWriter, WritesTheTableTheNotesAndTheFailures) {
  std::vector<ResultRecord> v;
  for (int s = 0; s < 14; ++s)
    v.push_back(MakeRecord("tts", "dsb", "seen", s, s < 11, kOutcomeTimeLimit,
                           "time limit: goal (red_block, on, table) never held"));
  for (int s = 0; s < 4; ++s)
    v.push_back(MakeRecord("expert", "dpp", "perturbed", s, s != 2, kOutcomeDeclaredFailure,
                           "declared failure: no grasp", true));
  v.push_back(MakeRecord("expert", "ss", "seen", 7, true, "", "", true));
  Table1Inputs in;
  in.notes = {"perception: renderer instance masks (stand-in for Grounding-DINO + SAM2)",
              "verifier: pairwise classifier (stand-in for InternVL2.5)"};
  in.result_files_read = 21;
  const std::string md = Render(BuildTable1(v, in));

  EXPECT_TRUE(Contains(md,
                       "| Controller | DSB Seen | DSB Perturbed | SS Seen | SS Unseen | "
                       "DPP Seen | DPP Unseen | DPP Perturbed | Average |\n"))
      << md;
  EXPECT_TRUE(Contains(md,
                       "| tts | 78.6% (11/14) [52.4–92.4] | — | — | — | — | — | — | "
                       "78.6% (1/7 columns) |\n"))
      << md;
  // 3/4: Wilson [0.3006, 0.9544]; 1/1: [0.2065, 1].
  EXPECT_TRUE(Contains(md,
                       "| expert (privileged) | — | — | 100.0% (1/1) [20.7–100.0] | — | — | "
                       "— | 75.0% (3/4) [30.1–95.4] | 87.5% (2/7 columns) |\n"))
      << md;
  // tts (not privileged) above the privileged expert.
  EXPECT_LT(md.find("| tts |"), md.find("| expert (privileged) |"));
  EXPECT_TRUE(Contains(md, "Result files read: 21; episodes in the table: 19.")) << md;
  EXPECT_TRUE(Contains(md,
                       "- perception: renderer instance masks (stand-in for Grounding-DINO "
                       "+ SAM2)\n"))
      << md;
  EXPECT_TRUE(Contains(md, "- verifier: pairwise classifier (stand-in for InternVL2.5)\n"));
  EXPECT_TRUE(Contains(md, "**tts**: 3 of 14 episodes failed.")) << md;
  EXPECT_TRUE(Contains(md,
                       "| 3 | time_limit | time limit: goal (red_block, on, table) never "
                       "held | dsb_seen seed 11, dsb_seen seed 12, dsb_seen seed 13 |\n"))
      << md;
  EXPECT_TRUE(Contains(md, "**expert (privileged)**: 1 of 5 episodes failed.")) << md;
  EXPECT_TRUE(Contains(md,
                       "| 1 | declared_failure | declared failure: no grasp | "
                       "dpp_perturbed seed 2 |\n"))
      << md;
  EXPECT_FALSE(Contains(md, "**Warnings**"));
}

TEST(MarkdownWriter, FullRowAverageHasNoColumnCountAndWarningsAreListed) {
  std::vector<ResultRecord> v;
  for (const Table1Column& c : Table1Columns()) v.push_back(MakeRecord("a|b", c.family, c.setting, 1, true));
  v.push_back(MakeRecord("a|b", "dsb", "unseen", 1, true));
  const std::string md = Render(BuildTable1(v));
  EXPECT_TRUE(Contains(md, "| a\\|b | 100.0% (1/1) [20.7–100.0] |")) << md;  // pipe escaped
  EXPECT_TRUE(Contains(md, " | 100.0% |\n")) << md;
  EXPECT_TRUE(Contains(md, "**Warnings**\n\n- 1 record(s) of family \"dsb\", setting \"unseen\"")) << md;
  EXPECT_TRUE(Contains(md, "**a|b**: 0 of 7 episodes failed.\n")) << md;
}

TEST(MarkdownWriter, HandMadeTableNamesEveryController) {
  const std::string md = Render(BuildTable1(HandMadeRecords()));
  EXPECT_TRUE(Contains(md, "| bc | — | — | — | 0.0% (0/4) [0.0–49.0] |")) << md;
  EXPECT_TRUE(Contains(md, "| tts | 66.7% (2/3) [20.8–93.9] |")) << md;
  EXPECT_TRUE(Contains(md,
                       "| 1 | error | error: physics blow-up: body # speed # m/s | "
                       "dpp_unseen seed 11 |"))
      << md;
}

}  // namespace
}  // namespace tts::metrics
