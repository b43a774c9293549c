#include "harness/learn/track_evaluation.h"

#include <gtest/gtest.h>

#include "harness/learn/track_examples.h"

namespace tts::learn {
namespace {

// One view with two points moving right by 1 px a step over H = 3; the second point is not
// seen at step 2 and its step 3 is past the segment's end; the other view has no points.
track::TrackExample Example() {
  track::TrackExample ex;
  auto& in = ex.input.views[0];
  in.uv = {10, 10, 20, 20};
  in.role = {0, 1};
  in.present = {1, 1};
  ex.prev_uv[0] = {9, 10, 20, 20};
  ex.prev_valid[0] = {1, 0};
  ex.prev_uv[1].clear();
  auto& t = ex.targets[0];
  t.uv = {11, 10, 12, 10, 13, 10, 21, 20, 22, 20, 0, 0};
  t.visible = {1, 1, 1, 1, 0, 0};
  t.valid = {1, 1, 1, 1, 1, 0};
  return ex;
}

TEST(TrackEvaluation, ZeroMotionAndConstantVelocityScores) {
  const auto ex = Example();
  TrackScore zero, cv;
  ScoreView(ex, ZeroMotion(ex, 3), 0, &zero);
  ScoreView(ex, ConstantVelocity(ex, 3), 0, &cv);
  // Zero motion: errors 1, 2, 3 (point 0) and 1 (point 1, seen only at step 1).
  EXPECT_EQ(zero.n_displacement, 4);
  EXPECT_DOUBLE_EQ(zero.ade(), (1 + 2 + 3 + 1) / 4.0);
  // FDE: point 0's step 3 (3 px); point 1's last valid step (2) is not seen, so not counted.
  EXPECT_EQ(zero.n_final, 1);
  EXPECT_DOUBLE_EQ(zero.fde(), 3.0);
  // Visible-always is right on 4 of 5 valid steps.
  EXPECT_EQ(zero.n_visibility, 5);
  EXPECT_DOUBLE_EQ(zero.visibility_accuracy(), 0.8);
  // Constant velocity: point 0 is exact, point 1 had no previous step (zero velocity).
  EXPECT_DOUBLE_EQ(cv.ade(), 1 / 4.0);
  EXPECT_EQ(zero.examples, 1);
  TrackScore none;
  ScoreView(ex, ZeroMotion(ex, 3), 1, &none);
  EXPECT_EQ(none.n_displacement, 0);
  EXPECT_EQ(none.examples, 0);
}

TEST(TrackEvaluation, SplitHoldsOutEveryFifthDemoAndValidatesOnTheLastOthers) {
  track::TrackDataConfig d;
  d.test_every = 5;
  d.validation_demos = 1;
  int test = 0, val = 0;
  for (int i = 0; i < 30; ++i) {
    const auto s = SplitOfDemo(i, 30, d);
    test += s == TrackSplit::kTest;
    val += s == TrackSplit::kValidation;
    if (i % 5 == 4) {
      EXPECT_EQ(s, TrackSplit::kTest) << i;
    }
  }
  EXPECT_EQ(test, 6);
  EXPECT_EQ(val, 1);
  EXPECT_EQ(SplitOfDemo(28, 30, d), TrackSplit::kValidation);
}

}  // namespace
}  // namespace tts::learn
