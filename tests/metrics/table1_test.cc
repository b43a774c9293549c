#include "metrics/table1.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/metrics/metrics_test_util.h"

namespace tts::metrics {
namespace {

using testing::HandMadeRecords;
using testing::MakeRecord;

enum Col { kDsbSeen, kDsbPerturbed, kSsSeen, kSsUnseen, kDppSeen, kDppUnseen, kDppPerturbed };

void ExpectCell(const Table1Cell& cell, int successes, int n) {
  EXPECT_EQ(cell.successes, successes);
  EXPECT_EQ(cell.n, n);
  if (n == 0) {
    EXPECT_TRUE(cell.empty());
    return;
  }
  EXPECT_DOUBLE_EQ(cell.rate, static_cast<double>(successes) / n);
  const Interval ci = Wilson(successes, n);
  EXPECT_DOUBLE_EQ(cell.ci.low, ci.low);
  EXPECT_DOUBLE_EQ(cell.ci.high, ci.high);
}

void ExpectEmptyExcept(const Table1Row& row, const std::vector<int>& filled) {
  for (int c = 0; c < 7; ++c) {
    bool is_filled = false;
    for (int f : filled) is_filled |= f == c;
    if (!is_filled) {
      EXPECT_TRUE(row.cells[c].empty()) << row.controller << " column " << c;
    }
  }
}

TEST(Table1, ColumnsAreThePapersInOrder) {
  std::vector<std::string> labels;
  for (const Table1Column& c : Table1Columns()) labels.push_back(c.label);
  EXPECT_EQ(labels, (std::vector<std::string>{"DSB Seen", "DSB Perturbed", "SS Seen", "SS Unseen", "DPP Seen",
                                              "DPP Unseen", "DPP Perturbed"}));
  EXPECT_EQ(Table1Columns()[kDppPerturbed].family, "dpp");
  EXPECT_EQ(Table1Columns()[kDppPerturbed].setting, "perturbed");
  EXPECT_EQ(Table1Columns()[kSsUnseen].id, "ss_unseen");
}

TEST(Table1, FromHandMadeRecords) {
  const Table1 t = BuildTable1(HandMadeRecords(), {{}, {"perception: renderer masks"}, 20});
  EXPECT_EQ(t.columns.size(), 7u);
  EXPECT_EQ(t.records_used, 16);
  EXPECT_EQ(t.result_files_read, 20);
  EXPECT_EQ(t.notes, std::vector<std::string>{"perception: renderer masks"});
  ASSERT_EQ(t.warnings.size(), 1u);
  EXPECT_EQ(t.warnings[0], "1 record(s) of family \"ss\", setting \"perturbed\" are in no Table I column");

  // Non-privileged by name, the privileged expert last.
  ASSERT_EQ(t.rows.size(), 3u);
  const Table1Row& bc = t.rows[0];
  const Table1Row& tts = t.rows[1];
  const Table1Row& expert = t.rows[2];
  EXPECT_EQ(bc.label, "bc");
  EXPECT_EQ(tts.label, "tts");
  EXPECT_FALSE(tts.privileged);
  EXPECT_EQ(expert.label, "expert (privileged)");
  EXPECT_TRUE(expert.privileged);

  ExpectCell(tts.cells[kDsbSeen], 2, 3);
  ExpectCell(tts.cells[kDppUnseen], 1, 2);
  EXPECT_EQ(tts.cells[kDppUnseen].errors, 1);
  ExpectEmptyExcept(tts, {kDsbSeen, kDppUnseen});
  ASSERT_TRUE(tts.average.has_value());
  EXPECT_DOUBLE_EQ(*tts.average, (2.0 / 3.0 + 0.5) / 2.0);  // unweighted, not 3/5
  EXPECT_EQ(tts.average_columns, 2);
  EXPECT_EQ(tts.failed_episodes, 2);

  ExpectCell(expert.cells[kDsbSeen], 2, 2);
  ExpectCell(expert.cells[kSsSeen], 1, 1);
  ExpectCell(expert.cells[kDppPerturbed], 3, 4);
  ExpectEmptyExcept(expert, {kDsbSeen, kSsSeen, kDppPerturbed});
  EXPECT_DOUBLE_EQ(*expert.average, (1.0 + 1.0 + 0.75) / 3.0);

  ExpectCell(bc.cells[kSsUnseen], 0, 4);
  EXPECT_DOUBLE_EQ(*bc.average, 0.0);
  EXPECT_EQ(bc.average_columns, 1);
}

TEST(Table1, FailureSummaryGroupsByOutcomeAndReasonWithoutNumbers) {
  const Table1 t = BuildTable1(HandMadeRecords());
  EXPECT_EQ(t.result_files_read, 17);  // not given: the number of records

  const Table1Row& bc = t.rows[0];
  ASSERT_EQ(bc.failures.size(), 1u);
  EXPECT_EQ(bc.failures[0].outcome, "time_limit");
  EXPECT_EQ(bc.failures[0].reason, "time limit: # of # subgoals at t = # s");
  EXPECT_EQ(bc.failures[0].count, 4);
  ASSERT_EQ(bc.failures[0].examples.size(), 3u);  // at most 3, smallest seeds
  EXPECT_EQ(bc.failures[0].examples[0].seed, 1u);
  EXPECT_EQ(bc.failures[0].examples[1].seed, 3u);
  EXPECT_EQ(bc.failures[0].examples[2].seed, 5u);
  EXPECT_EQ(bc.failures[0].examples[0].scenario, "ss_unseen");

  const Table1Row& tts = t.rows[1];
  ASSERT_EQ(tts.failures.size(), 2u);  // equal counts: by outcome, "error" first
  EXPECT_EQ(tts.failures[0].outcome, "error");
  EXPECT_EQ(tts.failures[0].reason, "error: physics blow-up: body # speed # m/s");
  EXPECT_EQ(tts.failures[0].examples[0].seed, 11u);
  EXPECT_EQ(tts.failures[1].outcome, "time_limit");
  EXPECT_EQ(tts.failures[1].reason, testing::kGoalNeverHeld);
  EXPECT_EQ(tts.failures[1].count, 1);

  const Table1Row& expert = t.rows[2];
  ASSERT_EQ(expert.failures.size(), 1u);
  EXPECT_EQ(expert.failures[0].outcome, "declared_failure");
  EXPECT_EQ(expert.failures[0].reason, "declared failure: no grasp after # attempts");
}

TEST(Table1, MostFrequentFailureFirst) {
  std::vector<ResultRecord> v;
  v.push_back(MakeRecord("c", "dsb", "seen", 1, false, kOutcomeTimeLimit, "time limit: a"));
  v.push_back(MakeRecord("c", "dsb", "seen", 2, false, kOutcomeTimeLimit, "time limit: b"));
  v.push_back(MakeRecord("c", "dsb", "seen", 3, false, kOutcomeTimeLimit, "time limit: b"));
  v.push_back(MakeRecord("c", "dsb", "seen", 4, false, kOutcomeDeclaredFailure, ""));
  const Table1 t = BuildTable1(v);
  const Table1Row& row = t.rows.at(0);
  ASSERT_EQ(row.failures.size(), 3u);
  EXPECT_EQ(row.failures[0].reason, "time limit: b");
  EXPECT_EQ(row.failures[0].count, 2);
  EXPECT_EQ(row.failures[1].outcome, "declared_failure");
  EXPECT_EQ(row.failures[1].reason, "");
  EXPECT_EQ(row.failures[2].reason, "time limit: a");
}

TEST(Table1, CallerOrderComesFirstAndListedControllersAlwaysGetARow) {
  Table1Inputs in;
  in.controller_order = {"tts", "ghost"};
  const Table1 t = BuildTable1(HandMadeRecords(), in);
  ASSERT_EQ(t.rows.size(), 4u);
  EXPECT_EQ(t.rows[0].controller, "tts");
  EXPECT_EQ(t.rows[1].controller, "ghost");
  EXPECT_EQ(t.rows[2].controller, "bc");
  EXPECT_EQ(t.rows[3].controller, "expert");
  EXPECT_FALSE(t.rows[1].average.has_value());
  ExpectEmptyExcept(t.rows[1], {});
}

TEST(Table1, MixedPrivilegeMarksTheRowPrivilegedAndWarns) {
  std::vector<ResultRecord> v = {MakeRecord("x", "dsb", "seen", 1, true),
                                 MakeRecord("x", "dsb", "seen", 2, true, "", "", true)};
  const Table1 t = BuildTable1(v);
  EXPECT_TRUE(t.rows.at(0).privileged);
  EXPECT_EQ(t.rows[0].label, "x (privileged)");
  ASSERT_EQ(t.warnings.size(), 1u);
  EXPECT_NE(t.warnings[0].find("\"x\""), std::string::npos);
}

TEST(Table1, NoRecordsGiveNoRows) {
  const Table1 t = BuildTable1({});
  EXPECT_TRUE(t.rows.empty());
  EXPECT_EQ(t.records_used, 0);
}

// Issue 8: a success on an episode whose perturbations did not all happen in full is no
// perturbed success; the cell counts it apart and says how many episodes were perturbed.
TEST(Table1, ASuccessWithoutFullPerturbationIsNotCounted) {
  std::vector<ResultRecord> records;
  for (std::uint64_t seed = 0; seed < 4; ++seed) {
    ResultRecord r = testing::MakeRecord("tts", "dsb", "perturbed", seed, true);
    r.perturbations = {{"more_frogs", "full", 1, 1, {"added 2 frogs"}}, {"fewer_frogs", "full", 1, 1, {"removed 2"}}};
    if (seed == 3) r.perturbations[1] = {"fewer_frogs", "none", 0, 1, {}};
    records.push_back(r);
  }
  const Table1 t = BuildTable1(records);
  ASSERT_EQ(t.rows.size(), 1u);
  const Table1Cell& cell = t.rows[0].cells[1];  // DSB Perturbed
  EXPECT_EQ(cell.n, 4);
  EXPECT_EQ(cell.successes, 3);
  EXPECT_EQ(cell.perturbed, 4);
  EXPECT_EQ(cell.fully_perturbed, 3);
  EXPECT_EQ(cell.unperturbed_successes, 1);
  ASSERT_EQ(t.rows[0].failures.size(), 1u);
  EXPECT_EQ(t.rows[0].failures[0].outcome, "success_not_fully_perturbed");
  EXPECT_NE(t.rows[0].failures[0].reason.find("fewer_frogs none"), std::string::npos);
}

TEST(NormalizeFailureReason, ReplacesNumbersButNotIdentifiers) {
  EXPECT_EQ(NormalizeFailureReason("error: physics blow-up: body 3 speed 1.5e+03 m/s"),
            "error: physics blow-up: body # speed # m/s");
  EXPECT_EQ(NormalizeFailureReason("goal (block_3, on, table) never held at t=-2.5"),
            "goal (block_3, on, table) never held at t=#");
  EXPECT_EQ(NormalizeFailureReason("  a   .5  b\tv1.2  "), "a # b v1.2");
  EXPECT_EQ(NormalizeFailureReason("12 of 13"), "# of #");
  EXPECT_EQ(NormalizeFailureReason(""), "");
}

}  // namespace
}  // namespace tts::metrics
