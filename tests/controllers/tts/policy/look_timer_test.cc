// When the controller looks again: after look_steps lost, counted across flickers, until seen
// for half of that on end.

#include "controllers/tts/policy/look_timer.h"

#include <string>

#include <gtest/gtest.h>

namespace tts::policy {
namespace {

// Steps the timer through `lost` (one character a step: 'L' lost, '.' seen); the steps it looked.
std::string Feed(LookTimer* timer, const std::string& lost) {
  std::string looked;
  for (char c : lost) looked += timer->Step(c == 'L') ? 'K' : '-';
  return looked;
}

TEST(LookTimer, LostOnEndItLooksAfterLookSteps) {
  LookTimer t(4);
  EXPECT_EQ(Feed(&t, "LLLLLL"), "---KKK");
}

TEST(LookTimer, AFlickerDoesNotStartTheCountAgain) {
  // dpp_perturbed 7107: a corner of the melon seen every few steps under the arm.
  LookTimer t(4);
  EXPECT_EQ(Feed(&t, "LL.LL"), "----K");
  // Seen for half of look_steps on end: the count starts again.
  LookTimer u(4);
  EXPECT_EQ(Feed(&u, "LL..LLL"), "-------");
}

TEST(LookTimer, ALookEndsOnceSeenForHalfOfLookStepsOnEnd) {
  LookTimer t(4);
  EXPECT_EQ(Feed(&t, "LLLL"), "---K");
  EXPECT_TRUE(t.started());
  // One seen step keeps it looking, a lost one again too; two seen on end end it.
  EXPECT_EQ(Feed(&t, ".L..L"), "KKK--");
}

TEST(LookTimer, StartedOnlyOnTheFirstStepOfALook) {
  LookTimer t(2);
  t.Step(true);
  EXPECT_FALSE(t.started());
  t.Step(true);
  EXPECT_TRUE(t.started());
  t.Step(true);
  EXPECT_FALSE(t.started());
  EXPECT_TRUE(t.looking());
}

TEST(LookTimer, ZeroStepsNeverLooks) {
  LookTimer t(0);
  EXPECT_EQ(Feed(&t, "LLLLLLLL"), "--------");
}

}  // namespace
}  // namespace tts::policy
