#include "controllers/expert/human_style.h"

#include <algorithm>
#include <cmath>

namespace tts::controllers::expert {

Eigen::Vector3d PathNoise::Offset(double t_s, double progress) const {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const Term& k : terms)
    for (int axis = 0; axis < 3; ++axis)
      sum[axis] += k.amplitude_m[axis] * std::sin(2 * M_PI * k.frequency_hz * t_s + k.phase_rad[axis]);
  const double fade = std::sin(M_PI * std::clamp(progress, 0.0, 1.0));
  return fade * fade * sum;
}

// A stream of its own: the episode seed scrambled (splitmix64's constants) so that it shares
// nothing with the other generators seeded from the same number (scenario draws, IK, OMPL).
HumanStyle::HumanStyle(std::uint64_t episode_seed, const HumanStyleOptions& options)
    : options_(options), rng_(episode_seed * 0x9E3779B97F4A7C15ull + 0xBF58476D1CE4E5B9ull) {
  speed_scale_ = Uniform(options_.min_speed_scale, options_.max_speed_scale);
  hover_m_ = Uniform(options_.min_hover_m, options_.max_hover_m);
}

double HumanStyle::Uniform(double lo, double hi) {
  const double u = static_cast<double>(rng_() >> 11) * 0x1.0p-53;
  return lo + u * (hi - lo);
}

Eigen::Vector2d HumanStyle::ApproachOffset() {
  const double angle = Uniform(-M_PI, M_PI);
  const double r = options_.max_approach_offset_m * Uniform(0.3, 1.0);
  return {r * std::cos(angle), r * std::sin(angle)};
}

double HumanStyle::Pause() {
  const double u = Uniform(0.0, 1.0);
  const double d = Uniform(options_.min_pause_s, options_.max_pause_s);  // drawn either way: one draw per boundary
  return u < options_.pause_probability ? d : 0.0;
}

PathNoise HumanStyle::TransitNoise() {
  PathNoise noise;
  const int n = std::max(1, options_.noise_terms);
  for (int k = 0; k < n; ++k) {
    PathNoise::Term t;
    const double a = options_.max_path_noise_m / n;
    t.amplitude_m << a * Uniform(0.3, 1.0), a * Uniform(0.3, 1.0), 0.5 * a * Uniform(0.3, 1.0);
    t.frequency_hz = Uniform(options_.min_noise_hz, options_.max_noise_hz);
    t.phase_rad << Uniform(-M_PI, M_PI), Uniform(-M_PI, M_PI), Uniform(-M_PI, M_PI);
    noise.terms.push_back(t);
  }
  return noise;
}

}  // namespace tts::controllers::expert
