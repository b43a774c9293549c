#include "controllers/tts/policy/release_spot.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tts::policy {
namespace {

Eigen::Vector2d LongAxis(const TopRectangle& y) { return {std::cos(y.long_yaw_rad), std::sin(y.long_yaw_rad)}; }

}  // namespace

std::vector<Eigen::Vector2d> Occupants(const TopRectangle& y, const std::vector<Eigen::Vector2d>& objects,
                                       const ReleaseSpotOptions& options) {
  const Eigen::Vector2d a = LongAxis(y), b(-a.y(), a.x());
  std::vector<Eigen::Vector2d> in;
  for (const Eigen::Vector2d& o : objects) {
    const Eigen::Vector2d d = o - y.centre;
    if (std::abs(d.dot(a)) <= y.half_long_m + options.inside_m && std::abs(d.dot(b)) <= y.half_short_m + options.inside_m)
      in.push_back(o);
  }
  return in;
}

std::optional<Eigen::Vector2d> ReleaseSpot(const TopRectangle& y, double x_half_m,
                                           const std::vector<Eigen::Vector2d>& occupants,
                                           const ReleaseSpotOptions& options) {
  if (occupants.empty() || y.half_long_m <= 0 || 1.0 - y.half_short_m / y.half_long_m < options.min_elongation)
    return std::nullopt;
  const double half = y.half_long_m - x_half_m - options.margin_m;
  if (half <= 0) return std::nullopt;
  const Eigen::Vector2d a = LongAxis(y);
  // Nine points along the centre line; room counts up to clear_m, then nearness to the centre.
  std::optional<Eigen::Vector2d> best;
  double best_score = -std::numeric_limits<double>::infinity();
  for (int i = 0; i <= 8; ++i) {
    const double t = (i / 4.0 - 1.0) * half;
    const Eigen::Vector2d q = y.centre + t * a;
    double room = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector2d& o : occupants) room = std::min(room, (q - o).norm());
    const double score = std::min(room, options.clear_m) - 0.1 * std::abs(t);
    if (score > best_score) {
      best_score = score;
      best = q;
    }
  }
  return best;
}

}  // namespace tts::policy
