#pragma once
// `tts dataset video`: one demo as a video for looking at. Both views side by side, scaled up;
// above them the time, scenario, seed and embodiment, the current transition and the current
// non-trivial relations of the table; on the views the point tracks of the current segment
// (like the paper's Fig. 5): the Lucas-Kanade tracks of the last frames as trails, one colour
// per instance (cyan the transition's subject x, magenta its object y), and the ground truth
// at the current frame as small hollow circles. Points the tracker lost, or ground truth not
// visible, are not drawn.

#include <string>
#include <vector>

#include "common/relations/triplet.h"
#include "harness/dataset/dataset_types.h"
#include "robots/camera_frame.h"

namespace tts::inspect {

struct VideoOptions {
  int scale = 3;           // each view pixel becomes scale x scale (128 -> 384), nearest
  int trail_frames = 10;   // length of the tracker trails, frames
  std::string frames_dir;  // also write every frames_every-th frame here as PNG, if set
  int frames_every = 10;
};

// The transition whose segment holds frame t: of the transitions with
// frame_start <= t <= frame_end, the one that started first, i.e. the segment still running
// (at a boundary frame, where one change completes and the next segment starts, the one
// completing: its tracks are shown to their last frame); the first in stored order on a tie;
// -1 when none does (after the last change).
int CurrentTransition(const dataset::DemoInfo& demo, int t);

// The relations of the sample's table other than apart and not_grasped, in pair order.
// Throws std::out_of_range on a code outside the vocabulary.
std::vector<relations::Triplet> CurrentRelations(const dataset::DemoInfo& demo, const dataset::Sample& sample);

// "x: r -> r' y"
std::string TransitionText(const dataset::Transition& t);

// One video frame (RGB): the banner and both views of `sample` (frame t of `demo`) with the
// tracks of the current segment (from `tracks`, as DatasetReader::ReadTracks gives them).
// frame_period_s: seconds per frame; 0 when unknown (the time is then shown as a frame number).
robots::RgbImage ComposeDemoFrame(const dataset::DemoInfo& demo, const std::vector<dataset::SegmentTracks>& tracks,
                                  const dataset::Sample& sample, int t, double frame_period_s,
                                  const VideoOptions& options = {});

struct VideoSummary {
  std::string demo;
  int frames = 0;
  double fps = 0;
  bool fps_known = false;  // from collection.record_every; else 15 fps was assumed
  int width = 0, height = 0;
  int pngs = 0;
};

// Writes demo `which` ("K" or "demo_K") of the dataset at `dataset_path` to `out_path`
// (MPEG-4, mp4v) at 15 / record_every fps. Throws DatasetInputError (dataset_input.h) on a
// bad dataset or demo, std::invalid_argument on bad options, std::runtime_error when an output
// cannot be written. A video left incomplete by an error is removed.
VideoSummary WriteDemoVideo(const std::string& dataset_path, const std::string& which, const std::string& out_path,
                            const VideoOptions& options = {});

}  // namespace tts::inspect
