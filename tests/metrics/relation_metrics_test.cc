#include "metrics/relation_metrics.h"

#include <sstream>

#include <gtest/gtest.h>

#include "metrics/table2.h"

namespace tts::metrics {
namespace {

TEST(MatchChanges, RecallPrecisionAndDelay) {
  const std::vector<RelationEvent> truth = {{"a", "b", 1, 2.0}, {"a", "b", 0, 5.0}, {"g", "a", 4, 3.0}};
  const std::vector<RelationEvent> flags = {
      {"a", "b", 1, 1.0},  // too early (window 0.5 s before)
      {"a", "b", 1, 2.4},  // detects the first change, 0.4 s late
      {"a", "b", 1, 2.6},  // a second flag of the same change: unmatched
      {"g", "a", 3, 3.1},  // wrong relation
      {"a", "b", 0, 6.5},  // 1.5 s late: too late
  };
  const ChangeMatch m = MatchChanges(truth, flags, 0.5, 1.0);
  EXPECT_EQ(m.true_changes, 3);
  EXPECT_EQ(m.detected, 1);
  EXPECT_EQ(m.flags, 5);
  EXPECT_EQ(m.matched_flags, 1);
  ASSERT_EQ(m.delays_s.size(), 1u);
  EXPECT_NEAR(m.delays_s[0], 0.4, 1e-12);
  ASSERT_EQ(m.missed.size(), 2u);
  EXPECT_EQ(m.missed[0].t_s, 3.0);
  EXPECT_EQ(m.missed[1].t_s, 5.0);
  EXPECT_THROW(MatchChanges(truth, flags, -1, 1), std::invalid_argument);
}

TEST(Table2, MarkdownHasWilsonIntervals) {
  Table2Row r;
  r.mode = "only_ltp";
  r.family = "ss";
  r.rollouts = 2;
  r.pair_checks = 10;
  r.pair_correct = 8;
  r.changes.true_changes = 4;
  r.changes.detected = 4;
  std::ostringstream md, csv;
  WriteTable2Markdown({r}, {"# t"}, md);
  WriteTable2Csv({r}, csv);
  EXPECT_NE(md.str().find("80.0% (8/10) [49.0–94.3]"), std::string::npos) << md.str();
  EXPECT_NE(md.str().find("100.0% (4/4)"), std::string::npos);
  EXPECT_NE(csv.str().find("only_ltp,ss,2,10,8,0.800000"), std::string::npos) << csv.str();
}

}  // namespace
}  // namespace tts::metrics
