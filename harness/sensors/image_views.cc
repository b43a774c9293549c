#include "harness/sensors/image_views.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tts::sensors {
namespace {

// A perceptually ordered ramp through five anchor colours (dark red, orange, yellow, cyan,
// dark blue), linearly interpolated.
void Ramp(double t, uint8_t* rgb) {
  static constexpr double kAnchors[5][3] = {
      {0.55, 0.05, 0.05}, {0.95, 0.45, 0.10}, {0.95, 0.90, 0.30}, {0.20, 0.75, 0.85}, {0.10, 0.15, 0.50}};
  t = std::clamp(t, 0.0, 1.0) * 4.0;
  const int i = std::min(3, static_cast<int>(t));
  const double f = t - i;
  for (int c = 0; c < 3; ++c)
    rgb[c] = static_cast<uint8_t>(std::lround(255 * ((1 - f) * kAnchors[i][c] + f * kAnchors[i + 1][c])));
}

}  // namespace

robots::RgbImage DepthColormap(const robots::DepthImage& depth, double near_m, double far_m) {
  if (near_m == 0 && far_m == 0) {
    near_m = std::numeric_limits<double>::max();
    for (float d : depth.data)
      if (d > 0) {
        near_m = std::min(near_m, static_cast<double>(d));
        far_m = std::max(far_m, static_cast<double>(d));
      }
  }
  robots::RgbImage out(depth.width, depth.height);
  const double span = std::max(far_m - near_m, 1e-6);
  for (size_t i = 0; i < depth.data.size(); ++i) {
    if (depth.data[i] <= 0) continue;  // stays black
    Ramp((depth.data[i] - near_m) / span, &out.data[3 * i]);
  }
  return out;
}

robots::RgbImage SegmentationColors(const robots::SegmentationImage& ids) {
  robots::RgbImage out(ids.width, ids.height);
  for (size_t i = 0; i < ids.data.size(); ++i) {
    const uint32_t id = ids.data[i];
    if (id == robots::kBackgroundId) continue;
    uint32_t h = id * 2654435761u;  // Knuth's multiplicative hash spreads neighbouring ids
    h ^= h >> 15;
    for (int c = 0; c < 3; ++c) out.data[3 * i + c] = static_cast<uint8_t>(60 + (h >> (8 * c)) % 196);
  }
  return out;
}

}  // namespace tts::sensors
