#pragma once
// How far a tracker's tracks are from ground truth: median pixel error and the fraction of
// points lost, per segment and pooled over a dataset.

#include <cstdint>
#include <vector>

#include "common/vision/tracks.h"

namespace tts::vision {

// Definitions (gt flag = visible, tracker flag = tracked; the two Tracks have the same points
// in the same order, as when both come from the same seeds):
//  - sample: a (frame f >= 1, point) where the point is visible in gt and tracked; its error is
//    the Euclidean distance between the two uv, px. Frame 0 is excluded: both start at the seed.
//  - eligible point: visible in gt at frame 0 and tracked at frame 0 (i.e. anchored and seeded
//    inside the image) and visible in gt at some frame f >= 1.
//  - lost point: an eligible point that, at some frame f >= 1, is visible in gt but no longer
//    tracked — the tracker gave up while the point could still be seen. Dropping a point that
//    is occluded (and stays so to the segment's end) is correct and is not counted.
//  - tracked_while_occluded: samples (f >= 1) tracked but not visible in gt; the tracker's
//    positions there cannot be checked (drift onto an occluder shows up here).
struct TrackError {
  double median_px = 0;  // over samples; 0 when there are none
  double mean_px = 0;
  long samples = 0;
  long eligible_points = 0;
  long lost_points = 0;
  double lost_fraction = 0;  // lost_points / eligible_points; 0 when none is eligible
  long tracked_while_occluded = 0;
};

// Pools samples and points over many segments (and views); the median is over all pooled
// samples, not a median of per-segment medians. Keeps every sample's error (4 bytes each).
class TrackErrorAccumulator {
 public:
  // Throws std::invalid_argument unless gt and tracked have the same frames, points and
  // instances and consistent array sizes.
  void Add(const Tracks& gt, const Tracks& tracked);
  TrackError Result() const;

 private:
  std::vector<float> errors_px_;
  long eligible_points_ = 0;
  long lost_points_ = 0;
  long tracked_while_occluded_ = 0;
};

// The error of one segment's tracks: TrackErrorAccumulator with one Add.
TrackError CompareTracks(const Tracks& gt, const Tracks& tracked);

}  // namespace tts::vision
