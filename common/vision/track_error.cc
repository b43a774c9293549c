#include "common/vision/track_error.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace tts::vision {
namespace {

void CheckShape(const Tracks& t, const char* which) {
  const size_t n = static_cast<size_t>(t.frames) * t.points;
  if (t.frames < 0 || t.points < 0 || t.uv.size() != 2 * n || t.flag.size() != n ||
      t.instance.size() != static_cast<size_t>(t.points))
    throw std::invalid_argument(std::string("CompareTracks: ") + which + " tracks: expected arrays of " +
                                std::to_string(2 * n) + ", " + std::to_string(n) + " and " + std::to_string(t.points) +
                                " values for " + std::to_string(t.frames) + " frames x " + std::to_string(t.points) +
                                " points, got " + std::to_string(t.uv.size()) + ", " + std::to_string(t.flag.size()) +
                                " and " + std::to_string(t.instance.size()));
}

}  // namespace

void TrackErrorAccumulator::Add(const Tracks& gt, const Tracks& tracked) {
  CheckShape(gt, "ground-truth");
  CheckShape(tracked, "tracker");
  if (gt.frames != tracked.frames || gt.points != tracked.points || gt.instance != tracked.instance)
    throw std::invalid_argument("CompareTracks: expected the same frames, points and instances, got " +
                                std::to_string(gt.frames) + "x" + std::to_string(gt.points) + " (ground truth) and " +
                                std::to_string(tracked.frames) + "x" + std::to_string(tracked.points) + " (tracker)" +
                                (gt.instance != tracked.instance ? " with other instances" : ""));
  for (int p = 0; p < gt.points; ++p) {
    const bool seeded = gt.frames > 0 && gt.Flag(0, p) && tracked.Flag(0, p);
    bool seen_later = false, lost = false;
    for (int f = 1; f < gt.frames; ++f) {
      const bool visible = gt.Flag(f, p), on = tracked.Flag(f, p);
      if (visible && on) {
        errors_px_.push_back(
            static_cast<float>(std::hypot(tracked.u(f, p) - gt.u(f, p), tracked.v(f, p) - gt.v(f, p))));
      }
      if (on && !visible) ++tracked_while_occluded_;
      seen_later = seen_later || visible;
      lost = lost || (visible && !on);
    }
    if (seeded && seen_later) {
      ++eligible_points_;
      if (lost) ++lost_points_;
    }
  }
}

TrackError TrackErrorAccumulator::Result() const {
  TrackError e;
  e.samples = static_cast<long>(errors_px_.size());
  e.eligible_points = eligible_points_;
  e.lost_points = lost_points_;
  e.tracked_while_occluded = tracked_while_occluded_;
  e.lost_fraction = eligible_points_ > 0 ? static_cast<double>(lost_points_) / eligible_points_ : 0.0;
  if (!errors_px_.empty()) {
    std::vector<float> sorted = errors_px_;
    std::sort(sorted.begin(), sorted.end());
    const size_t n = sorted.size();
    e.median_px = n % 2 == 1 ? sorted[n / 2] : 0.5 * (static_cast<double>(sorted[n / 2 - 1]) + sorted[n / 2]);
    e.mean_px = std::accumulate(sorted.begin(), sorted.end(), 0.0) / static_cast<double>(n);
  }
  return e;
}

TrackError CompareTracks(const Tracks& gt, const Tracks& tracked) {
  TrackErrorAccumulator acc;
  acc.Add(gt, tracked);
  return acc.Result();
}

}  // namespace tts::vision
