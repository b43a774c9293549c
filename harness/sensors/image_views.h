#pragma once
// Pictures of non-colour images for people to look at.

#include "robots/camera_frame.h"

namespace tts::sensors {

// Depth as colours, near warm to far cool, over [near_m, far_m] (automatic from the valid
// pixels when both are 0); pixels with no depth are black.
robots::RgbImage DepthColormap(const robots::DepthImage& depth_m, double near_m = 0, double far_m = 0);

// Each id its own stable colour (a hash), background black.
robots::RgbImage SegmentationColors(const robots::SegmentationImage& ids);

}  // namespace tts::sensors
