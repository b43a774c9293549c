#pragma once
// `tts dataset info`: what a dataset file holds, in numbers: demos by embodiment, frames,
// image size, per-scenario lengths, transitions and their types, the collection's attempts,
// and the point tracker's error against ground truth over every stored track.

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "common/vision/track_error.h"

namespace tts::inspect {

struct ScenarioSummary {
  std::string scenario;
  int demos = 0;
  long frames = 0;
  double mean_frames = 0;
  double mean_length_s = 0;     // mean_frames * frame period; 0 when the period is unknown
  double mean_transitions = 0;  // per demo
};

// A distinct transition type (x, r -> r', y) and how often it occurs in the file.
struct TransitionTypeCount {
  std::string subject, relation_from, relation_to, object;
  int count = 0;
  std::string Label() const;  // "(x, r -> r', y)"
};

struct ViewTrackSummary {
  std::string view;  // "third_person" | "eye_in_hand"
  int segments = 0;  // segments with tracks in this view
  long points = 0;   // summed over segments
  vision::TrackError error;
};

struct DatasetInfo {
  std::string path;
  uint64_t file_bytes = 0;
  int format_version = 0;
  int demos = 0, robot_demos = 0, human_demos = 0, annotated_demos = 0;
  long frames = 0;
  std::vector<std::string> image_sizes;              // distinct "WxH" over the demos (one in a normal file)
  std::optional<int> record_every;                   // from /data@env_args "collection"
  double frame_period_s = 0;                         // record_every / 15 Hz; 0 when unknown
  std::optional<int64_t> attempts, failed_attempts;  // /data@attempts, @failed_attempts
  std::vector<ScenarioSummary> scenarios;            // in order of first appearance
  long transitions = 0;
  double mean_transitions = 0;  // per demo
  int demos_without_transitions = 0;
  std::vector<TransitionTypeCount> transition_types;  // most frequent first, then by label
  int segments_with_tracks = 0;
  std::vector<ViewTrackSummary> tracks;  // third_person, eye_in_hand
  long frames_verified = 0;              // frames read back whole (verify)
};

// Reads the file's metadata and every stored track; with `verify`, also every frame of every
// demo (images included), so that a damaged chunk anywhere is found. Throws DatasetInputError
// (dataset_input.h) on a file it cannot read.
DatasetInfo ReadDatasetInfo(const std::string& path, bool verify = false);

// Plain aligned text; at most `top_transitions` transition types (all if < 0).
void WriteInfoText(const DatasetInfo& info, std::ostream& out, int top_transitions = 10);
// One JSON object with every field (all transition types).
std::string InfoJson(const DatasetInfo& info);

}  // namespace tts::inspect
