#include "harness/sensors/mask_extents.h"

#include <algorithm>

namespace tts::sensors {

std::map<uint16_t, MaskExtent> MaskExtents(const robots::SegmentationImage& segmentation) {
  struct Box {
    int pixels = 0, u0 = 1 << 30, v0 = 1 << 30, u1 = -1, v1 = -1;
  };
  std::map<uint16_t, Box> boxes;
  for (int v = 0; v < segmentation.height; ++v)
    for (int u = 0; u < segmentation.width; ++u) {
      const uint16_t id = segmentation.at(u, v);
      if (id == robots::kBackgroundId) continue;
      Box& b = boxes[id];
      ++b.pixels;
      b.u0 = std::min(b.u0, u);
      b.v0 = std::min(b.v0, v);
      b.u1 = std::max(b.u1, u);
      b.v1 = std::max(b.v1, v);
    }
  std::map<uint16_t, MaskExtent> out;
  for (const auto& [id, b] : boxes)
    out[id] = {b.pixels, b.u1 - b.u0 + 1, b.v1 - b.v0 + 1,
               std::min({b.u0, b.v0, segmentation.width - 1 - b.u1, segmentation.height - 1 - b.v1})};
  return out;
}

}  // namespace tts::sensors
