#include "controllers/expert/trajectory.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace tts::controllers::expert {

std::vector<Vector7d> Densify(const std::vector<Vector7d>& path, double max_step_rad) {
  std::vector<Vector7d> out;
  if (path.empty()) return out;
  out.push_back(path.front());
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Vector7d d = path[i] - path[i - 1];
    const int n = std::max(1, static_cast<int>(std::ceil(d.cwiseAbs().maxCoeff() / max_step_rad)));
    for (int k = 1; k <= n; ++k) out.push_back(path[i - 1] + d * (static_cast<double>(k) / n));
  }
  return out;
}

std::vector<Vector7d> TimeParameterize(const std::vector<Vector7d>& path, const TimingLimits& limits, double dt_s,
                                       const std::vector<Eigen::Vector3d>* tcp) {
  std::vector<Vector7d> samples;
  if (path.size() < 2) return samples;
  if (path.size() == 2) {
    // One segment cannot start and end at rest at constant acceleration: split it.
    const std::vector<Vector7d> split = {path[0], (path[0] + path[1]) / 2, path[1]};
    std::vector<Eigen::Vector3d> split_tcp;
    if (tcp) split_tcp = {(*tcp)[0], ((*tcp)[0] + (*tcp)[1]) / 2, (*tcp)[1]};
    return TimeParameterize(split, limits, dt_s, tcp ? &split_tcp : nullptr);
  }
  const std::size_t n = path.size() - 1;  // segments
  // Path parameter: joint-space length. Per segment: length, speed and acceleration caps.
  std::vector<double> len(n), vcap(n), acap(n);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    const Vector7d d = path[i + 1] - path[i];
    len[i] = d.norm();
    vcap[i] = acap[i] = kInf;
    if (len[i] < 1e-12) continue;
    const Vector7d u = d / len[i];
    for (int j = 0; j < 7; ++j) {
      if (std::abs(u[j]) < 1e-12) continue;
      vcap[i] = std::min(vcap[i], limits.max_velocity[j] / std::abs(u[j]));
      acap[i] = std::min(acap[i], limits.max_acceleration[j] / std::abs(u[j]));
    }
    if (tcp) {
      const double tcp_len = ((*tcp)[i + 1] - (*tcp)[i]).norm();
      if (tcp_len > 1e-12) {
        const double ratio = len[i] / tcp_len;  // joint length per metre of TCP travel
        if (limits.max_tcp_speed_mps > 0) vcap[i] = std::min(vcap[i], limits.max_tcp_speed_mps * ratio);
        if (limits.max_tcp_accel_mps2 > 0) acap[i] = std::min(acap[i], limits.max_tcp_accel_mps2 * ratio);
      }
    }
  }
  // Speeds at the points: at rest at both ends; a point's cap is that of both its segments;
  // a corner also caps it so that the jump of the joint velocity vector across it stays
  // within one control period's acceleration.
  std::vector<double> v(n + 1, 0.0);
  for (std::size_t k = 1; k < n; ++k) {
    double cap = std::min(vcap[k - 1], vcap[k]);
    if (len[k - 1] > 1e-12 && len[k] > 1e-12) {
      const Vector7d turn = (path[k + 1] - path[k]) / len[k] - (path[k] - path[k - 1]) / len[k - 1];
      for (int j = 0; j < 7; ++j)
        if (std::abs(turn[j]) > 1e-9) cap = std::min(cap, limits.max_acceleration[j] * dt_s / std::abs(turn[j]));
    }
    v[k] = cap;
  }
  for (std::size_t k = 1; k <= n; ++k)
    v[k] = std::min(v[k], std::sqrt(v[k - 1] * v[k - 1] + 2 * acap[k - 1] * len[k - 1]));
  for (std::size_t k = n; k-- > 0;) v[k] = std::min(v[k], std::sqrt(v[k + 1] * v[k + 1] + 2 * acap[k] * len[k]));
  // Times at the points, the speed varying linearly in time over a segment (constant
  // acceleration): dt = 2 L / (v0 + v1).
  std::vector<double> t(n + 1, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    const double vs = v[k] + v[k + 1];
    // (Both ends at rest only on a zero-length neighbourhood: then as a bang-bang move.)
    t[k + 1] = t[k] + (len[k] < 1e-12 ? 0.0 : (vs > 1e-12 ? 2 * len[k] / vs : 2 * std::sqrt(len[k] / acap[k])));
  }
  const double total = t[n];
  if (!(total < 600.0))
    throw std::runtime_error("TimeParameterize: a path of " + std::to_string(n) + " segments would take " +
                             std::to_string(total) + " s (expected a finite, reasonable duration)");
  std::size_t seg = 0;
  for (int step = 1;; ++step) {
    const double ts = std::min(step * dt_s, total);
    while (seg < n - 1 && t[seg + 1] < ts) ++seg;
    const double T = t[seg + 1] - t[seg];
    double s = 1.0;  // fraction of the segment's length at time ts
    if (T > 1e-12) {
      const double tau = ts - t[seg];
      const double a = (v[seg + 1] - v[seg]) / T;
      s = len[seg] > 1e-12 ? std::clamp((v[seg] * tau + 0.5 * a * tau * tau) / len[seg], 0.0, 1.0) : 1.0;
    }
    samples.push_back(path[seg] + s * (path[seg + 1] - path[seg]));
    if (ts >= total) break;
  }
  samples.back() = path.back();
  return samples;
}

}  // namespace tts::controllers::expert
