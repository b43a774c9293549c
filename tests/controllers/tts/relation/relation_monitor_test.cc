#include "controllers/tts/relation/relation_monitor.h"

#include <gtest/gtest.h>

#include <deque>

#include "common/relations/vocabulary.h"
#include "tests/controllers/tts/relation/scripted_ltp.h"
#include "tests/controllers/tts/relation/two_block_views.h"

namespace tts::relation {
namespace {

namespace rel = tts::relations;

using testing::ScriptedLtp;

TEST(LtpMonitor, TableIsDebouncedAndChangesAreReportedOnce) {
  auto ltp = std::make_shared<ScriptedLtp>(std::deque<std::string>{"apart", "on", "apart", "on", "on", "on"});
  auto monitor = MakeLtpMonitor(ltp, 2);
  EXPECT_EQ(monitor->mode(), "only_ltp");
  const auto views = testing::TwoBlockViews();
  const auto instances = testing::PerceiveTwoBlocks(views);

  std::vector<int> table;
  std::vector<size_t> changes;
  for (int k = 0; k < 6; ++k) {
    const RelationCheck check = monitor->Check(views, instances, 0.08);
    // Both ordered pairs of two objects are perceived and have feasible relations.
    ASSERT_EQ(check.table.size(), 2u);
    table.push_back(check.CodeOf("red_block", "blue_block"));
    changes.push_back(check.changes.size());
    if (!check.changes.empty()) {
      EXPECT_EQ(check.events.at(0), "flag (red_block, apart -> on, blue_block)");
      EXPECT_EQ(check.verifier_calls, 0);
      EXPECT_EQ(check.modelled_compute_s, 0.0);
    }
  }
  const int apart = rel::Code("apart"), on = rel::Code("on");
  // A single "on" between two "apart"s is ignored; two agreeing checks make the change.
  EXPECT_EQ(table, (std::vector<int>{apart, apart, apart, apart, on, on}));
  EXPECT_EQ(changes, (std::vector<size_t>{0, 0, 0, 0, 1, 0}));
  EXPECT_EQ(monitor->Check(views, {{}, {}}, 0.08).table.size(), 0u);  // nothing perceived
  monitor->Reset();
}

TEST(LtpMonitor, RefusesNoModel) { EXPECT_THROW(MakeLtpMonitor(nullptr, 2), std::invalid_argument); }

}  // namespace
}  // namespace tts::relation
