#pragma once
// Scoring predicted tracks against the recorded ones (issue 12 item 4): average displacement
// error (ADE: mean px over every valid step of every point where ground truth sees it), final
// displacement error (FDE: px at each point's last valid step, if seen there) and visibility
// accuracy (predicted probability > 0.5 against gt_visible, over valid steps); and the two
// baselines that need no training: zero motion and constant velocity of the last step.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "controllers/tts/track/track_model.h"

namespace tts::learn {

struct TrackScore {
  double sum_displacement_px = 0;
  int64_t n_displacement = 0;  // (point, step) pairs
  double sum_final_px = 0;
  int64_t n_final = 0;  // points
  int64_t visibility_correct = 0, n_visibility = 0;
  int64_t examples = 0;
  double ade() const { return n_displacement > 0 ? sum_displacement_px / n_displacement : 0.0; }
  double fde() const { return n_final > 0 ? sum_final_px / n_final : 0.0; }
  double visibility_accuracy() const {
    return n_visibility > 0 ? static_cast<double>(visibility_correct) / n_visibility : 0.0;
  }
  void Add(const TrackScore& o);
};

// Adds the prediction of one example's view `view` to `score`.
void ScoreView(const track::TrackExample& example, const track::TrackOutput& prediction, int view, TrackScore* score);

// Every point stays where it is, always visible.
track::TrackOutput ZeroMotion(const track::TrackExample& example, int horizon);
// Every point keeps the velocity of its last step (zero at a segment's first frame), visible.
track::TrackOutput ConstantVelocity(const track::TrackExample& example, int horizon);

}  // namespace tts::learn
