#include "common/vision/point_seeds.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace tts::vision {
namespace {

// Chessboard distance of every pixel to the nearest pixel outside the mask (0 outside), with
// everything beyond the image counted as outside. Two-pass chamfer with unit weights, which is
// exact for the chessboard metric.
std::vector<int> BorderDistance(const Mask& m) {
  const int w = m.width, h = m.height;
  const int inf = std::numeric_limits<int>::max() / 2;
  std::vector<int> d(static_cast<size_t>(w) * h);
  const auto at = [&](int u, int v) { return (u < 0 || u >= w || v < 0 || v >= h) ? 0 : d[v * w + u]; };
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      if (m.at(u, v) == 0) {
        d[v * w + u] = 0;
        continue;
      }
      int best = inf;
      for (int du = -1; du <= 1; ++du) best = std::min(best, at(u + du, v - 1) + 1);
      best = std::min(best, at(u - 1, v) + 1);
      d[v * w + u] = best;
    }
  for (int v = h - 1; v >= 0; --v)
    for (int u = w - 1; u >= 0; --u) {
      int& here = d[v * w + u];
      if (here == 0) continue;
      for (int du = -1; du <= 1; ++du) here = std::min(here, at(u + du, v + 1) + 1);
      here = std::min(here, at(u + 1, v) + 1);
    }
  return d;
}

struct Pixel {
  int u, v;
};

std::vector<Pixel> GridHits(const std::vector<int>& d, int w, int min_d, int u0, int u1, int v0, int v1, int step) {
  // Centre the grid in the box so that both sides lose the same amount.
  const int ou = u0 + ((u1 - u0) % step) / 2, ov = v0 + ((v1 - v0) % step) / 2;
  std::vector<Pixel> hits;
  for (int v = ov; v <= v1; v += step)
    for (int u = ou; u <= u1; u += step)
      if (d[static_cast<size_t>(v) * w + u] >= min_d) hits.push_back({u, v});
  return hits;
}

void SeedOne(const Mask& m, int instance, int per_instance, int preferred_margin_px, std::vector<SeedPoint>& out) {
  if (m.data.size() != static_cast<size_t>(m.width) * m.height || m.width < 0 || m.height < 0)
    throw std::invalid_argument("SeedPoints: mask " + std::to_string(instance) + " has " +
                                std::to_string(m.data.size()) + " values for a " + std::to_string(m.width) + "x" +
                                std::to_string(m.height) + " image");
  if (per_instance == 0 || m.empty()) return;
  const std::vector<int> d = BorderDistance(m);
  // The largest margin that still leaves per_instance pixels (d > margin).
  int min_d = 1;
  for (int margin = preferred_margin_px; margin >= 0; --margin) {
    const long kept = std::count_if(d.begin(), d.end(), [&](int x) { return x > margin; });
    if (kept >= per_instance || margin == 0) {
      min_d = margin + 1;
      break;
    }
  }
  int u0 = m.width, u1 = -1, v0 = m.height, v1 = -1;
  for (int v = 0; v < m.height; ++v)
    for (int u = 0; u < m.width; ++u)
      if (d[static_cast<size_t>(v) * m.width + u] >= min_d) {
        u0 = std::min(u0, u), u1 = std::max(u1, u), v0 = std::min(v0, v), v1 = std::max(v1, v);
      }
  if (u1 < 0) return;  // empty mask

  // Largest step whose grid still hits per_instance kept pixels (step 1 hits all of them).
  std::vector<Pixel> hits = GridHits(d, m.width, min_d, u0, u1, v0, v1, 1);
  const int max_step = std::max(u1 - u0, v1 - v0) + 1;
  for (int step = 2; step <= max_step; ++step) {
    std::vector<Pixel> h = GridHits(d, m.width, min_d, u0, u1, v0, v1, step);
    if (static_cast<int>(h.size()) >= per_instance) hits = std::move(h);
  }
  const size_t n = hits.size(), k = std::min(n, static_cast<size_t>(per_instance));
  for (size_t i = 0; i < k; ++i) {
    const Pixel& p = hits[(2 * i + 1) * n / (2 * k)];  // evenly spaced: floor((i + 0.5) n / k)
    out.push_back({p.u + 0.5f, p.v + 0.5f, instance});
  }
}

}  // namespace

std::vector<SeedPoint> SeedPoints(const Mask& mask_x, const Mask& mask_y, int per_instance, int preferred_margin_px) {
  if (per_instance < 0 || preferred_margin_px < 0)
    throw std::invalid_argument("SeedPoints: expected per_instance >= 0 and preferred_margin_px >= 0, got " +
                                std::to_string(per_instance) + " and " + std::to_string(preferred_margin_px));
  std::vector<SeedPoint> seeds;
  SeedOne(mask_x, 0, per_instance, preferred_margin_px, seeds);
  SeedOne(mask_y, 1, per_instance, preferred_margin_px, seeds);
  return seeds;
}

}  // namespace tts::vision
