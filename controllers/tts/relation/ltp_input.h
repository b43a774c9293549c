#pragma once
// The LTP's input, as plain data: one token per perceived instance (the union of the labels
// seen in the views), each with, per view, a masked crop and geometry (box, depth statistics,
// and the 3-D centroid and height extent of its pixels in the world frame, from depth and the
// camera pose a robot knows), plus the feasibility mask of every ordered pair (which relations
// of R the pair's kinds allow). Built without LibTorch, so it is testable and cheap to cache.

#include <cstdint>
#include <string>
#include <vector>

#include "controllers/tts/perception/instance_view.h"
#include "robots/camera_frame.h"

namespace tts::relation {

struct LtpFeatureConfig {
  int crop_px = 32;      // masked crops are crop_px x crop_px
  double margin = 0.15;  // the crop's box grows by this fraction of its size on each side
};

// Per view: 4 crop channels (masked R, G, B in [0,1], mask) and kGeometrySize numbers.
inline constexpr int kCropChannels = 4;
inline constexpr int kGeometrySize = 15;
inline constexpr int kNumViews = 2;
inline constexpr int kProprioSize = 1;  // per token: the gripper's opening (0 for other tokens)
// What kind of thing a token is; decides the feasible relations of its pairs.
enum class InstanceKind : int { kGripper = 0, kLeftPan = 1, kRightPan = 2, kObject = 3 };
inline constexpr int kNumKinds = 4;
InstanceKind KindOfLabel(const std::string& label);

struct LtpInput {
  int crop_px = 32;
  std::vector<std::string> labels;  // N tokens, sorted by label
  std::vector<int> kinds;           // N, InstanceKind
  // N x kNumViews x kCropChannels x crop_px x crop_px
  std::vector<float> crops;
  // N x kNumViews x kGeometrySize
  std::vector<float> geometry;
  // Proprioception: the gripper's opening (m; a human video's hand aperture), which the
  // gripper's token carries (grasped vs over is hard to see in a crop).
  float gripper_width_m = 0;
  // N x N x |R|: 1 where relation r is feasible for (i, j); all 0 on the diagonal.
  std::vector<uint8_t> feasible;
  int size() const { return static_cast<int>(labels.size()); }
  int index_of(const std::string& label) const;  // -1 if absent
};

// Sizes a model of this config takes per token (what a checkpoint records as input_shape).
std::vector<int64_t> LtpInputShape(const LtpFeatureConfig& config);

// `views[k]` with its perceived instances `instances[k]` (same number of views, kNumViews), and
// the gripper's opening from proprioception.
// Throws std::invalid_argument on a view count other than kNumViews.
LtpInput BuildLtpInput(const std::vector<robots::CameraFrame>& views,
                       const std::vector<std::vector<perception::InstanceView>>& instances, double gripper_width_m,
                       const LtpFeatureConfig& config);

// The feasibility mask of a set of labels (N x N x |R|), as BuildLtpInput fills it.
std::vector<uint8_t> FeasibilityMask(const std::vector<std::string>& labels);

}  // namespace tts::relation
