#pragma once
// The verifier's input for one ordered pair (x, y), as plain data: per view a high-resolution
// crop of the pair's union box (masked RGB, the mask of x, the mask of y, depth relative to
// the pair), the two instances' geometry and kinds (from the LTP's tokens, ltp_input.h), the
// gripper's opening, and the relations feasible for the pair (the verifier classifies only
// among those). Crops are stored as bytes (64x64x6 per view is 24 KB instead of 96 KB), so
// the training set of every annotated demo fits in memory. Built without LibTorch.

#include <cstdint>
#include <string>
#include <vector>

#include "controllers/tts/perception/instance_view.h"
#include "controllers/tts/relation/ltp_input.h"
#include "robots/camera_frame.h"

namespace tts::relation {

struct VerifierFeatureConfig {
  int crop_px = 64;     // the pair's crop is crop_px x crop_px per view
  double margin = 0.2;  // the union box grows by this fraction of its size on each side
};

// Crop channels per view: R, G, B (inside either mask, else 0), mask of x, mask of y, depth.
inline constexpr int kVerifierChannels = 6;
// Depth channel: byte 128 + (d - pair's mean depth) / kVerifierDepthStepM, clamped to 1..255;
// 0 where neither mask has depth.
inline constexpr double kVerifierDepthStepM = 0.002;

struct VerifierInput {
  int crop_px = 64;
  std::string subject, object;
  int subject_kind = 0, object_kind = 0;  // InstanceKind
  // kNumViews x kVerifierChannels x crop_px x crop_px bytes (0..255).
  std::vector<uint8_t> crops;
  // 2 (subject, object) x kNumViews x kGeometrySize, as the LTP's tokens have them.
  std::vector<float> geometry;
  float gripper_width_m = 0;
  std::vector<uint8_t> feasible;  // |R|: 1 where the relation is feasible for the pair
  int num_feasible() const;
};

// Sizes a verifier of this config takes (what its checkpoint records as input_shape).
std::vector<int64_t> VerifierInputShape(const VerifierFeatureConfig& config);

// The input of pair (tokens.labels[i], tokens.labels[j]): geometry, kinds and feasibility from
// `tokens` (BuildLtpInput of the same views and instances), crops from `views` and the masks
// in `instances` (kNumViews each). Throws std::invalid_argument on bad indices or view counts.
VerifierInput BuildVerifierInput(const LtpInput& tokens, int i, int j, const std::vector<robots::CameraFrame>& views,
                                 const std::vector<std::vector<perception::InstanceView>>& instances,
                                 const VerifierFeatureConfig& config);

// The masked RGB crop of one view as an 8-bit RGB image (crop_px x crop_px, row-major), the
// picture an endpoint verifier is shown; a second image with x's mask red and y's blue.
std::vector<uint8_t> VerifierRgb(const VerifierInput& input, int view);
std::vector<uint8_t> VerifierMaskOverlay(const VerifierInput& input, int view);

}  // namespace tts::relation
