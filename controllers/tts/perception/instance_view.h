#pragma once
// One detected instance in one camera view, as the perception stand-in (or a real detector +
// segmenter) gives it: the detector's noun, its mask, its box and depth statistics.

#include <cstdint>
#include <string>
#include <vector>

#include "robots/camera_frame.h"

namespace tts::perception {

using Mask = robots::Image<uint8_t, 1>;  // 1 inside the instance, 0 outside; the view's size

struct InstanceView {
  std::string label;  // the detector's noun, e.g. "red_block", "gripper", "left_pan"
  Mask mask;
  int pixels = 0;  // mask area
  // Bounding box of the mask, px: columns [u0, u1), rows [v0, v1).
  int u0 = 0, v0 = 0, u1 = 0, v1 = 0;
  // Depth over the mask's pixels that have depth, m (all 0 when none has).
  double depth_mean_m = 0, depth_min_m = 0, depth_max_m = 0, depth_std_m = 0;
};

}  // namespace tts::perception
