#include "controllers/tts/perception/object_estimate.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include "common/vision/camera_model.h"

namespace tts::perception {

double FoldAngle(double a, double period) {
  a = std::fmod(a, period);
  if (a > period / 2) a -= period;
  if (a <= -period / 2) a += period;
  return a;
}

ObjectEstimate EstimateObject(const std::vector<robots::CameraFrame>& views,
                              const std::vector<std::vector<InstanceView>>& instances, const std::string& label,
                              double top_band_m) {
  std::vector<Eigen::Vector3d> cloud;
  for (size_t k = 0; k < views.size() && k < instances.size(); ++k) {
    const robots::CameraFrame& f = views[k];
    const auto& K = f.K;
    if (f.depth_m.empty() || K.fx <= 0 || K.fy <= 0) continue;
    for (const InstanceView& inst : instances[k]) {
      if (inst.label != label || inst.mask.width != f.depth_m.width || inst.mask.height != f.depth_m.height) continue;
      for (int v = inst.v0; v < inst.v1; ++v)
        for (int u = inst.u0; u < inst.u1; ++u) {
          if (!inst.mask.at(u, v)) continue;
          const double d = f.depth_m.at(u, v);
          if (!(d > 0) || !std::isfinite(d)) continue;
          // Pixel centres at +0.5 (docs/dataset.md).
          cloud.push_back(vision::Unproject(K, f.world_T_cam, Eigen::Vector2d(u + 0.5, v + 0.5), d));
        }
    }
  }
  ObjectEstimate e;
  e.points = static_cast<int>(cloud.size());
  if (cloud.empty()) return e;
  e.seen = true;
  std::vector<double> z;
  z.reserve(cloud.size());
  for (const auto& p : cloud) z.push_back(p.z());
  const size_t q = static_cast<size_t>(0.95 * static_cast<double>(z.size() - 1));
  std::nth_element(z.begin(), z.begin() + static_cast<std::ptrdiff_t>(q), z.end());
  const double top = z[q];
  const auto on_top = [&](const Eigen::Vector3d& p) { return p.z() >= top - top_band_m && p.z() <= top + top_band_m; };
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int n = 0;
  for (const auto& p : cloud)
    if (on_top(p)) {
      sum += p;
      ++n;
    }
  e.top_centre = sum / std::max(n, 1);
  e.top_centre.z() = top;
  if (n < 3) return e;
  // The top's points in xy about their mean (at most ~2000, every k-th).
  std::vector<Eigen::Vector2d> pts;
  const int every = std::max(1, n / 2000);
  int i = 0;
  for (const auto& p : cloud)
    if (on_top(p) && i++ % every == 0)
      pts.push_back(p.head<2>() - e.top_centre.head<2>());
  // The extent along axes turned by a: 2nd to 98th percentile (a few stray pixels do not count).
  struct Extent {
    double lo_a, hi_a, lo_b, hi_b;
    double area() const { return (hi_a - lo_a) * (hi_b - lo_b); }
  };
  std::vector<double> a(pts.size()), b(pts.size());
  const auto extent = [&](double angle) {
    const double c = std::cos(angle), s = std::sin(angle);
    for (size_t k = 0; k < pts.size(); ++k) {
      a[k] = c * pts[k].x() + s * pts[k].y();
      b[k] = -s * pts[k].x() + c * pts[k].y();
    }
    const auto lo = static_cast<std::ptrdiff_t>(0.02 * static_cast<double>(pts.size() - 1));
    const auto hi = static_cast<std::ptrdiff_t>(0.98 * static_cast<double>(pts.size() - 1));
    Extent x{};
    std::nth_element(a.begin(), a.begin() + lo, a.end());
    x.lo_a = a[lo];
    std::nth_element(a.begin(), a.begin() + hi, a.end());
    x.hi_a = a[hi];
    std::nth_element(b.begin(), b.begin() + lo, b.end());
    x.lo_b = b[lo];
    std::nth_element(b.begin(), b.begin() + hi, b.end());
    x.hi_b = b[hi];
    return x;
  };
  // The smallest enclosing rectangle over turns of 1 degree in [0, 90): its sides are the top's
  // sides (also when only part of the top is seen, the occluded part cut off straight).
  constexpr int kSteps = 90;
  double best_angle = 0, best_area = std::numeric_limits<double>::infinity(), worst_area = 0;
  Extent best{};
  for (int k = 0; k < kSteps; ++k) {
    const double angle = (M_PI / 2) * k / kSteps;
    const Extent x = extent(angle);
    if (x.area() < best_area) {
      best_area = x.area();
      best_angle = angle;
      best = x;
    }
    worst_area = std::max(worst_area, x.area());
  }
  e.yaw4_rad = FoldAngle(best_angle, M_PI / 2);
  e.strength4 = worst_area > 0 ? 1.0 - best_area / worst_area : 0.0;
  const double len_a = best.hi_a - best.lo_a, len_b = best.hi_b - best.lo_b;
  e.yaw2_rad = FoldAngle(len_a >= len_b ? best_angle : best_angle + M_PI / 2, M_PI);
  e.half_long_m = 0.5 * std::max(len_a, len_b);
  e.half_short_m = 0.5 * std::min(len_a, len_b);
  e.strength2 = std::max(len_a, len_b) > 0 ? 1.0 - std::min(len_a, len_b) / std::max(len_a, len_b) : 0.0;
  // The centre: the middle of that rectangle (unlike the mean it does not depend on how densely
  // each view sees each part).
  const Eigen::Vector2d mid_local(0.5 * (best.lo_a + best.hi_a), 0.5 * (best.lo_b + best.hi_b));
  const Eigen::Vector2d mid = Eigen::Rotation2Dd(best_angle) * mid_local;
  e.top_centre.head<2>() += mid;
  double r2 = 0;
  for (const auto& p : pts) r2 += (p - mid).squaredNorm();
  e.top_radius_m = std::sqrt(r2 / static_cast<double>(pts.size()));
  return e;
}

}  // namespace tts::perception
