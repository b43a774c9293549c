#pragma once
// The point tracks of a recorded demo's transition segments (issue 4, docs/dataset.md
// "Tracks"): for each transition (x, r -> r', y) and each view, points are seeded inside the
// masks of x and y at the segment's first frame and followed to its last, (a) as ground truth,
// projecting the object-fixed 3-D points under each frame's camera and instance poses with a
// depth test for visibility, and (b) by pyramidal Lucas-Kanade on the rendered RGB frames with
// a forward-backward check, the tracker that runs on real videos too.
//
// Masks come from the segmentation image; a part of a bigger object (a scale's pan) keeps
// only the pixels whose 3-D point lies in its box. The gripper's points follow its TCP frame
// (the fingers' own motion while they close is not modelled).

#include <vector>

#include "common/vision/ground_truth_tracks.h"
#include "common/vision/lk_tracker.h"
#include "common/vision/track_error.h"
#include "harness/collect/episode_recorder.h"
#include "harness/dataset/dataset_types.h"

namespace tts::collect {

struct TrackOptions {
  int points_per_instance = 16;  // per view: up to 32 points per segment
  double part_box_margin_m = 0.005;
  vision::GtTrackOptions ground_truth;
  vision::LkOptions lucas_kanade;
};

// One SegmentTracks per transition, in order. Adds every segment's tracker-vs-truth error to
// `error` when given.
std::vector<dataset::SegmentTracks> ComputeSegmentTracks(const RecordedEpisode& episode,
                                                         const std::vector<dataset::Transition>& transitions,
                                                         const TrackOptions& options,
                                                         vision::TrackErrorAccumulator* error = nullptr);

// The mask of instance i in view `view` (0 third person, 1 eye in hand) at sample t.
vision::Mask InstanceMask(const RecordedEpisode& episode, int view, int t, int instance, double part_box_margin_m);

}  // namespace tts::collect
