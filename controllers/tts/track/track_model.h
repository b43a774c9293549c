#pragma once
// The Track Predictor behind a LibTorch-free interface (issue 12; ATM-style, one model for
// both views): per view a Transformer over image patch tokens, mask tokens (a small CNN over
// the masks of x and y, and each patch's share of either mask), a relation-change token
// (embeddings of r and r') and one token per point (its position and its role: on x or on y);
// each point token's output gives its displacement for steps 1..H and its visibility. The
// views share weights and are told apart by a view embedding. The language-conditioned
// baseline (Conditioning::kLanguage) replaces the mask tokens, the roles and the relation
// token with one token of the instruction's hashed words. Implementation: track_torch.cc.

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "controllers/tts/learning/checkpoint_meta.h"
#include "controllers/tts/track/track_config.h"
#include "controllers/tts/track/track_input.h"

namespace tts::track {

// What a view's points did after the input frame: positions and visibility for steps 1..H,
// and `valid` (0 where the step is unknown: past the segment's end, or the point is absent).
struct TrackViewTarget {
  std::vector<float> uv;         // Q * H * 2, px
  std::vector<uint8_t> visible;  // Q * H
  std::vector<uint8_t> valid;    // Q * H
};

struct TrackExample {
  TrackInput input;
  std::array<TrackViewTarget, kNumViews> targets;
  // Each point's position one step before the input frame (constant-velocity baseline);
  // prev_valid 0 at a segment's first frame or where it was not visible.
  std::array<std::vector<float>, kNumViews> prev_uv;
  std::array<std::vector<uint8_t>, kNumViews> prev_valid;
  int demo = 0;         // global demo id (split by demo)
  int frame = 0;        // the input frame's sample index in its demo
  int transition = -1;  // its transition (index into the demo's transitions)
};

class TrackPredictor {
 public:
  virtual ~TrackPredictor() = default;
  // A freshly initialised model (weights from `seed`).
  static std::unique_ptr<TrackPredictor> Create(const TrackConfig& config, uint64_t seed);
  // A trained one. Throws std::runtime_error naming the file when it is not a track checkpoint,
  // or (when given) its model name or input shape differs from `expected`'s.
  static std::unique_ptr<TrackPredictor> Load(const std::string& checkpoint_path,
                                              const TrackConfig* expected = nullptr);

  // Both views in one call. Throws std::invalid_argument on inputs of the wrong size (image
  // size, more than max_points points).
  virtual TrackOutput Predict(const TrackInput& input) = 0;
  virtual std::vector<TrackOutput> PredictBatch(const std::vector<const TrackInput*>& inputs) = 0;
  virtual const TrackConfig& config() const = 0;
  virtual const learning::CheckpointMeta& meta() const = 0;
  virtual int64_t num_parameters() const = 0;
};

struct TrackTrainResult {
  int64_t steps = 0;
  double samples_per_s = 0;
  double val_ade_px = 0;
  bool resumed = false;
};

// Trains on `train` (validation on `val`), checkpointing into out_dir (learning/train_loop_
// torch.h: resumable, deterministic per seed and thread count). Writes OUT/checkpoint.pt,
// OUT/<model>.pt (weights and metadata only), OUT/curves.csv/.png.
TrackTrainResult TrainTrack(const TrackConfig& config, const std::vector<TrackExample>& train,
                            const std::vector<TrackExample>& val, const std::string& commit, const std::string& out_dir,
                            int64_t stop_after_steps = 0);

std::string HashTrackExamples(const std::vector<TrackExample>& train, const std::vector<TrackExample>& val);

void SetTrackThreads(int threads);

}  // namespace tts::track
