#include "controllers/tts/relation/change_flag.h"

#include <gtest/gtest.h>

namespace tts::relation {
namespace {

// Logits of one pair over 3 relations, the middle one infeasible; argmax over the feasible.
TEST(FeasibleArgmax, IgnoresInfeasibleRelations) {
  const float logits[3] = {0.1f, 9.0f, 0.5f};
  const unsigned char feasible[3] = {1, 0, 1};
  EXPECT_EQ(FeasibleArgmax(logits, feasible, 3), 2);
  const unsigned char none[3] = {0, 0, 0};
  EXPECT_EQ(FeasibleArgmax(logits, none, 3), -1);
}

TEST(ChangeFlagger, FlagsOnlyAChangeThatHoldsForTheWindow) {
  ChangeFlagger f(2);
  // A scripted sequence of per-check logits of one pair (relations 0 = apart, 1 = on):
  // a one-check flicker to `on`, then a real change to `on`, then back to `apart`.
  const float seq[][2] = {{2, 0}, {2, 0}, {0, 2}, {2, 0}, {0, 3}, {0, 3}, {0, 3}, {1, 0}, {1, 0}};
  const unsigned char feasible[2] = {1, 1};
  std::vector<int> flagged_at;
  std::vector<Flag> flags;
  for (int t = 0; t < 9; ++t) {
    if (auto fl = f.Observe("a", "b", FeasibleArgmax(seq[t], feasible, 2))) {
      flagged_at.push_back(t);
      flags.push_back(*fl);
    }
  }
  EXPECT_EQ(flagged_at, (std::vector<int>{5, 8}));
  ASSERT_EQ(flags.size(), 2u);
  EXPECT_EQ(flags[0].from, 0);
  EXPECT_EQ(flags[0].to, 1);
  EXPECT_EQ(flags[1].from, 1);
  EXPECT_EQ(flags[1].to, 0);
  EXPECT_EQ(f.Current("a", "b"), 0);
  EXPECT_EQ(f.Current("b", "a"), -1);
}

TEST(ChangeFlagger, WindowOfOneFlagsEveryChangeAndSetOverrides) {
  ChangeFlagger f(1);
  EXPECT_FALSE(f.Observe("a", "b", 0));  // the first check only sets the state
  EXPECT_TRUE(f.Observe("a", "b", 1));
  EXPECT_FALSE(f.Observe("a", "b", 1));
  f.Set("a", "b", 0);  // e.g. the verifier rejected it
  EXPECT_TRUE(f.Observe("a", "b", 1));
  EXPECT_THROW(ChangeFlagger(0), std::invalid_argument);
}

}  // namespace
}  // namespace tts::relation
