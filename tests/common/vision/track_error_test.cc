#include "common/vision/track_error.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace tts::vision {
namespace {

// 3 frames, 4 points. Ground truth: points 0, 1 visible throughout; 2 visible in frames 0-1
// and occluded in 2; 3 never visible (a seed without depth).
Tracks GroundTruth() {
  Tracks gt(3, 4);
  gt.instance = {0, 0, 1, 1};
  for (int f = 0; f < 3; ++f)
    for (int p = 0; p < 4; ++p) {
      gt.SetUv(f, p, 10.0f * p + f, 20.0f + f);
      gt.SetFlag(f, p, p < 2 || (p == 2 && f < 2));
    }
  return gt;
}

// The tracker: point 0 is off by (0.6, 0.8) = 1 px in frame 1 and (1.2, -1.6) = 2 px in frame 2;
// point 1 by 3 px in frame 1 and lost in frame 2; point 2 by 0.5 px in frame 1 and lost in
// frame 2 (while occluded: correct); point 3 "tracked" throughout.
Tracks Tracker() {
  Tracks lk = GroundTruth();
  for (int f = 0; f < 3; ++f)
    for (int p = 0; p < 4; ++p) lk.SetFlag(f, p, true);
  lk.SetUv(1, 0, lk.u(1, 0) + 0.6f, lk.v(1, 0) + 0.8f);
  lk.SetUv(2, 0, lk.u(2, 0) + 1.2f, lk.v(2, 0) - 1.6f);
  lk.SetUv(1, 1, lk.u(1, 1) - 3.0f, lk.v(1, 1));
  lk.SetFlag(2, 1, false);
  lk.SetUv(1, 2, lk.u(1, 2), lk.v(1, 2) + 0.5f);
  lk.SetFlag(2, 2, false);
  lk.SetUv(0, 0, 99.0f, 99.0f);  // frame 0 is not compared
  return lk;
}

TEST(TrackError, HandMadePairGivesTheExpectedFigures) {
  const TrackError e = CompareTracks(GroundTruth(), Tracker());
  // Samples (f >= 1, visible and tracked): 1, 2 (point 0), 3 (point 1), 0.5 (point 2).
  EXPECT_EQ(e.samples, 4);
  EXPECT_NEAR(e.median_px, (1.0 + 2.0) / 2, 1e-6);
  EXPECT_NEAR(e.mean_px, (1.0 + 2.0 + 3.0 + 0.5) / 4, 1e-6);
  // Eligible: 0, 1, 2 (visible at frame 0 and later); 3 never visible. Lost: only 1.
  EXPECT_EQ(e.eligible_points, 3);
  EXPECT_EQ(e.lost_points, 1);
  EXPECT_NEAR(e.lost_fraction, 1.0 / 3, 1e-12);
  // Point 3 in frames 1, 2 (never visible).
  EXPECT_EQ(e.tracked_while_occluded, 2);
}

TEST(TrackError, AccumulatorPoolsSamplesAndPoints) {
  TrackErrorAccumulator acc;
  acc.Add(GroundTruth(), Tracker());
  // A second segment: one point, 2 frames, tracked with a 10 px error.
  Tracks gt(2, 1), lk(2, 1);
  for (int f = 0; f < 2; ++f) {
    gt.SetFlag(f, 0, true);
    lk.SetFlag(f, 0, true);
  }
  lk.SetUv(1, 0, 6.0f, 8.0f);
  acc.Add(gt, lk);
  const TrackError e = acc.Result();
  // Pooled samples {0.5, 1, 2, 3, 10}: median 2 (not the mean of the per-segment medians).
  EXPECT_EQ(e.samples, 5);
  EXPECT_NEAR(e.median_px, 2.0, 1e-6);
  EXPECT_EQ(e.eligible_points, 4);
  EXPECT_EQ(e.lost_points, 1);
  EXPECT_NEAR(e.lost_fraction, 0.25, 1e-12);
}

TEST(TrackError, EmptyAndMismatched) {
  const TrackError none = TrackErrorAccumulator().Result();
  EXPECT_EQ(none.samples, 0);
  EXPECT_EQ(none.median_px, 0);
  EXPECT_EQ(none.lost_fraction, 0);
  EXPECT_EQ(CompareTracks(Tracks(0, 3), Tracks(0, 3)).eligible_points, 0);

  EXPECT_THROW(CompareTracks(Tracks(3, 4), Tracks(2, 4)), std::invalid_argument);
  Tracks other = GroundTruth();
  other.instance[0] = 1;
  EXPECT_THROW(CompareTracks(GroundTruth(), other), std::invalid_argument);
  Tracks broken = GroundTruth();
  broken.flag.pop_back();
  EXPECT_THROW(CompareTracks(broken, GroundTruth()), std::invalid_argument);
}

}  // namespace
}  // namespace tts::vision
