#pragma once
// The stand-in for Grounding-DINO + SAM2 prompted with the instruction's and the scene's nouns
// (ARCHITECTURE §6): instances per view from the instance masks a camera frame carries when a
// controller asks for segmentation (ControllerSpecs::needs_segmentation), labelled with the
// nouns a detector would return. Which segmentation id is which noun comes from `LabelMap`,
// the part a real detector would do by grounding the nouns; simulator ids never leave here.
// Degradations (all drawn from the seed, so an episode's perception is reproducible): mask
// dilation/erosion, per-frame misses, label swaps between two detections.

#include <cstdint>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "controllers/tts/perception/instance_view.h"
#include "robots/camera_frame.h"

namespace tts::perception {

// Segmentation id -> the noun it stands for. Ids not in the map are not detected.
using LabelMap = std::map<uint16_t, std::string>;

struct PerceptionOptions {
  int mask_grow_px = 0;         // > 0 dilates every mask by that many px, < 0 erodes
  double miss_probability = 0;  // per instance and frame: not detected
  double swap_probability = 0;  // per frame: two detections swap labels
  int min_pixels = 1;           // smaller masks are not detected
};

class PerceptionStandIn {
 public:
  // Throws std::invalid_argument on probabilities outside [0, 1] or min_pixels < 1.
  PerceptionStandIn(const PerceptionOptions& options, uint64_t seed);

  // The instances of one view, in the order of `labels`' ids. Throws std::invalid_argument
  // if the frame has no segmentation (the controller did not ask for it) or its size differs
  // from its RGB image's.
  std::vector<InstanceView> Perceive(const robots::CameraFrame& frame, const LabelMap& labels);

  const PerceptionOptions& options() const { return options_; }

 private:
  PerceptionOptions options_;
  std::mt19937_64 rng_;
};

// Mask statistics (area, box, depth) of `mask` over `depth_m`; what Perceive fills in.
void ComputeStatistics(const robots::DepthImage& depth_m, InstanceView* view);
// Square-structuring-element dilation (grow > 0) or erosion (grow < 0) of a mask by |grow| px.
Mask GrowMask(const Mask& mask, int grow);

}  // namespace tts::perception
