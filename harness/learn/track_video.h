#pragma once
// `tts tracks show`: a demo as a video of the Track Predictor at work. Each frame of each
// transition segment: per view (rows: third person, eye in hand) the predicted tracks of the
// next H steps (left) beside the recorded ground truth of the same steps (right), points on x
// cyan and on y magenta, a dot where each point is now; above, the frame, the demo and the
// current triplet x: r -> r' y.

#include <string>

#include "controllers/tts/track/track_model.h"

namespace tts::learn {

struct TrackVideoSummary {
  int frames = 0;
  int width = 0, height = 0;
  double mean_ade_px = 0;  // of the model over the video's frames (ground-truth-visible steps)
};

// Writes demo `which` ("K" or "demo_K") of `dataset_path` to `out_path` (MPEG-4, mp4v, 15 fps);
// with `frames_dir` also every 10th frame as PNG. Throws std::runtime_error naming the file on a
// bad dataset or demo, or an output that cannot be written.
TrackVideoSummary WriteTrackVideo(track::TrackPredictor& model, const std::string& dataset_path,
                                  const std::string& which, const std::string& out_path,
                                  const std::string& frames_dir = "");

}  // namespace tts::learn
