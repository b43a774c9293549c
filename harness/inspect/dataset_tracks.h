#pragma once
// The point tracks of a dataset segment (dataset::ViewTracks) as the tracking library's
// tracking::Tracks: the same uv layout (L, Q, 2), pixel centres at +0.5, and instances.

#include "harness/dataset/dataset_types.h"
#include "harness/tracking/tracks.h"

namespace tts::inspect {

// Ground truth: uv = gt_uv, flag = gt_visible. Throws std::invalid_argument on arrays that do
// not match frames x points.
tracking::Tracks GroundTruthTracks(const dataset::ViewTracks& v);
// The image tracker: uv = lk_uv, flag = lk_tracked.
tracking::Tracks TrackerTracks(const dataset::ViewTracks& v);

}  // namespace tts::inspect
