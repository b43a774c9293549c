#include "harness/sensors/camera_noise.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace tts::sensors {

void ApplyCameraNoise(const robots::CameraNoise& noise, std::mt19937_64* rng, robots::CameraFrame* frame) {
  if (noise.rgb_std > 0) {
    std::normal_distribution<double> n(0.0, noise.rgb_std);
    for (uint8_t& v : frame->rgb.data) v = static_cast<uint8_t>(std::clamp(std::lround(v + n(*rng)), 0L, 255L));
  }
  robots::DepthImage& depth = frame->depth_m;
  if (noise.depth_edge_hole_probability > 0) {
    // Edges from the clean depth, before any noise is added.
    const int w = depth.width, h = depth.height;
    std::vector<char> edge(static_cast<size_t>(w) * h, 0);
    for (int v = 0; v < h; ++v)
      for (int u = 0; u < w; ++u) {
        const float z = depth.at(u, v);
        for (const auto& [du, dv] : {std::pair{1, 0}, std::pair{0, 1}}) {
          if (u + du >= w || v + dv >= h) continue;
          if (std::abs(depth.at(u + du, v + dv) - z) > noise.depth_edge_jump_m) {
            edge[static_cast<size_t>(v) * w + u] = 1;
            edge[static_cast<size_t>(v + dv) * w + u + du] = 1;
          }
        }
      }
    std::bernoulli_distribution hole(noise.depth_edge_hole_probability);
    for (size_t i = 0; i < edge.size(); ++i)
      if (edge[i] && hole(*rng)) depth.data[i] = 0.0f;
  }
  if (noise.depth_std_per_m2 > 0) {
    std::normal_distribution<double> n(0.0, 1.0);
    for (float& z : depth.data)
      if (z > 0) z = static_cast<float>(std::max(0.0, z + noise.depth_std_per_m2 * z * z * n(*rng)));
  }
}

}  // namespace tts::sensors
