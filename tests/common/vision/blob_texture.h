#pragma once
// Test helper: a smooth random texture to track. Grey 128 plus dense Gaussian blobs (about
// one per 40 px, sigma 2-4 px) of random sign, size and tint, defined on the continuous plane
// so that any sub-pixel motion of it can be rendered exactly. Deterministic for a seed (raw
// mt19937 draws, no implementation-defined distributions).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "robots/camera_frame.h"

namespace tts::vision {

class BlobTexture {
 public:
  static constexpr int kSize = 128;

  explicit BlobTexture(uint32_t seed, int count = 700) {
    std::mt19937 rng(seed);
    const auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * (rng() / 4294967296.0); };
    for (int i = 0; i < count; ++i) {
      Blob b;
      b.u = uniform(-20, kSize + 20);
      b.v = uniform(-20, kSize + 20);
      b.sigma = uniform(2.0, 4.0);
      const double sign = rng() % 2 ? 1.0 : -1.0;
      const double grey = sign * uniform(30, 70);
      for (double& a : b.rgb) a = grey + uniform(-20, 20);
      blobs_.push_back(b);
    }
  }

  // A kSize x kSize image whose pixel (i, j) shows the texture at texture_of(centre), with the
  // centre at (i + 0.5, j + 0.5) (common/vision/camera_model.h).
  robots::RgbImage RenderMapped(const std::function<Eigen::Vector2d(double u, double v)>& texture_of) const {
    robots::RgbImage img(kSize, kSize);
    for (int j = 0; j < kSize; ++j)
      for (int i = 0; i < kSize; ++i) {
        const Eigen::Vector2d t = texture_of(i + 0.5, j + 0.5);
        double rgb[3] = {128, 128, 128};
        for (const Blob& b : blobs_) {
          const double x = t.x() - b.u, y = t.y() - b.v;
          const double r2 = (x * x + y * y) / (b.sigma * b.sigma);
          if (r2 > 25) continue;
          const double g = std::exp(-0.5 * r2);
          for (int c = 0; c < 3; ++c) rgb[c] += b.rgb[c] * g;
        }
        for (int c = 0; c < 3; ++c) img.at(i, j, c) = static_cast<uint8_t>(std::clamp(std::lround(rgb[c]), 0L, 255L));
      }
    return img;
  }

  // The texture moved by (du, dv) px: the value at (u, v) is the original's at (u - du, v - dv).
  robots::RgbImage Render(double du, double dv) const {
    return RenderMapped([=](double u, double v) { return Eigen::Vector2d(u - du, v - dv); });
  }

 private:
  struct Blob {
    double u, v, sigma, rgb[3];
  };
  std::vector<Blob> blobs_;
};

}  // namespace tts::vision
