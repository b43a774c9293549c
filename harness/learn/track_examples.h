#pragma once
// Track Predictor examples from a recorded dataset (docs/dataset.md, /tracks): for every
// transition segment (x, r -> r', y) and every stride-th frame f of it, per view the frame's
// image, the masks of x and y (their segmentation ids), the segment's points where they are at
// f (ground-truth tracks, or the image tracker's with data.source: lk), and as targets where
// they are over f+1..f+H (valid only inside the segment). Split by demo: every test_every-th
// demo of a file is held out for `tts tracks eval`, the last validation_demos of the others
// validate, the rest train.

#include <string>
#include <vector>

#include "controllers/tts/track/track_model.h"
#include "harness/dataset/dataset_reader.h"

namespace tts::learn {

enum class TrackSplit { kTrain, kValidation, kTest };

// Where demo `index` of a file with `num_demos` demos goes.
TrackSplit SplitOfDemo(int index, int num_demos, const track::TrackDataConfig& data);

// The instruction of a demo's episode, drawn again from the scenario text stored in the file's
// env_args and the demo's seed (what the language-conditioned baseline reads). Throws
// std::runtime_error naming the file when env_args has no scenario text.
std::string InstructionOf(const dataset::DatasetReader& reader, const dataset::DemoInfo& demo);

// "ss" of "ss_seen".
std::string FamilyOf(const dataset::DemoInfo& demo);

// Every example of a demo, tagged `demo_id`. Throws std::runtime_error naming the file, demo
// and what was expected when images are not image_px square.
std::vector<track::TrackExample> ExtractTrackExamples(const dataset::DatasetReader& reader,
                                                      const dataset::DemoInfo& demo, const track::TrackConfig& config,
                                                      int demo_id);

struct TrackTrainingData {
  std::vector<track::TrackExample> train, val;
  int train_demos = 0, val_demos = 0;
  std::vector<std::string> summary;  // one line per file
};

// The train and validation examples of `files` (test demos are not read). max_demos > 0 reads
// only that many train demos per file (quick runs).
TrackTrainingData LoadTrackTrainingData(const std::vector<std::string>& files, const track::TrackConfig& config,
                                        int max_demos = 0);

}  // namespace tts::learn
