#pragma once
// The point tracks of a dataset segment (dataset::ViewTracks) as the tracking library's
// vision::Tracks: the same uv layout (L, Q, 2), pixel centres at +0.5, and instances.

#include "common/vision/tracks.h"
#include "harness/dataset/dataset_types.h"

namespace tts::inspect {

// Ground truth: uv = gt_uv, flag = gt_visible. Throws std::invalid_argument on arrays that do
// not match frames x points.
vision::Tracks GroundTruthTracks(const dataset::ViewTracks& v);
// The image tracker: uv = lk_uv, flag = lk_tracked.
vision::Tracks TrackerTracks(const dataset::ViewTracks& v);

}  // namespace tts::inspect
