#pragma once
// How large each instance is in a segmentation image: its pixel count and the width and height
// of its bounding box, px. What "an object is N px across" means in docs/cameras.md.

#include <cstdint>
#include <map>

#include "robots/camera_frame.h"

namespace tts::sensors {

struct MaskExtent {
  int pixels = 0;
  int width_px = 0;   // bounding box, columns
  int height_px = 0;  // bounding box, rows
  int margin_px = 0;  // pixels between the bounding box and the nearest image edge (0: at the edge)
  bool at_border() const { return margin_px == 0; }                              // possibly cut off
  int across_px() const { return width_px < height_px ? width_px : height_px; }  // the smaller side
};

// Every id but the background, with its extent.
std::map<uint16_t, MaskExtent> MaskExtents(const robots::SegmentationImage& segmentation);

}  // namespace tts::sensors
