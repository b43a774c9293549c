#include "harness/inspect/dataset_tracks.h"

#include <stdexcept>
#include <string>

namespace tts::inspect {
namespace {

void CheckShape(const dataset::ViewTracks& v) {
  const size_t n = static_cast<size_t>(v.frames) * static_cast<size_t>(v.points);
  if (v.frames < 0 || v.points < 0 || v.instance.size() != static_cast<size_t>(v.points) || v.gt_uv.size() != 2 * n ||
      v.lk_uv.size() != 2 * n || v.gt_visible.size() != n || v.lk_tracked.size() != n)
    throw std::invalid_argument("tracks: arrays do not match " + std::to_string(v.frames) + " frames x " +
                                std::to_string(v.points) + " points");
}

vision::Tracks Convert(const dataset::ViewTracks& v, const std::vector<float>& uv, const std::vector<uint8_t>& flag) {
  CheckShape(v);
  vision::Tracks t;
  t.frames = v.frames;
  t.points = v.points;
  t.uv = uv;
  t.flag = flag;
  t.instance = v.instance;
  return t;
}

}  // namespace

vision::Tracks GroundTruthTracks(const dataset::ViewTracks& v) { return Convert(v, v.gt_uv, v.gt_visible); }
vision::Tracks TrackerTracks(const dataset::ViewTracks& v) { return Convert(v, v.lk_uv, v.lk_tracked); }

}  // namespace tts::inspect
