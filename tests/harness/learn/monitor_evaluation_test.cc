#include "harness/learn/monitor_evaluation.h"

#include <gtest/gtest.h>

namespace tts::learn {
namespace {

dataset::Transition T(int start, int end, const std::string& x, const std::string& r0, const std::string& r1,
                      const std::string& y) {
  return {start, end, x, r0, r1, y};
}

// The pan swings level -> higher -> level within 8 frames: with checks every 5 frames the
// 'higher' state (3 frames) cannot be seen; the changes before and after it can.
TEST(MonitorEvaluation, PersistentTransitionsDropStatesShorterThanACheck) {
  const std::vector<dataset::Transition> tr = {
      T(0, 3, "left_pan", "level", "lower", "right_pan"),       // holds to 172
      T(10, 20, "gripper", "not_grasped", "over", "w"),         // holds to 40 (another pair)
      T(170, 172, "left_pan", "lower", "level", "right_pan"),   // holds 3 frames
      T(172, 175, "left_pan", "level", "higher", "right_pan"),  // holds 5 frames
      T(178, 180, "left_pan", "higher", "level", "right_pan"),  // holds to the end (183)
      T(35, 40, "gripper", "over", "grasped", "w")};            // holds to the end
  EXPECT_EQ(PersistentTransitions(tr, 183, 5), (std::vector<size_t>{0, 1, 3, 5}));
  EXPECT_EQ(PersistentTransitions(tr, 183, 1).size(), tr.size());
  EXPECT_EQ(PersistentTransitions(tr, 200, 6), (std::vector<size_t>{0, 1, 4, 5}));
  EXPECT_TRUE(PersistentTransitions({}, 100, 5).empty());
}

}  // namespace
}  // namespace tts::learn
