#pragma once
// Human-like variation of the expert's demonstrations, for driving the human hand
// (ExpertOptions::human_style): how fast this person moves, how high they hover, from which
// side they come down onto a grasp or a placement, where they pause, and a slight smooth
// waviness of their transits. Everything is drawn from the episode seed by a generator of its
// own (std::mt19937_64; uniform numbers from its raw output, so the draws are the same with
// every standard library), in the order the expert asks: the same seed and the same world
// give the same demonstration.

#include <cstdint>
#include <random>
#include <vector>

#include <Eigen/Core>

namespace tts::controllers::expert {

struct HumanStyleOptions {
  double min_speed_scale = 0.6, max_speed_scale = 1.3;  // on every speed and velocity limit
  double min_hover_m = 0.08, max_hover_m = 0.18;        // pre-grasp height above the grasp
  // The hover point a descent starts from is this far at most to the side of the point above
  // its end (uniform direction, at least 30% of it), so the final approach comes in slanted.
  double max_approach_offset_m = 0.05;
  // At a phase boundary (a motion finished), a pause of [min, max] s with this probability.
  double pause_probability = 0.35;
  double min_pause_s = 0.2, max_pause_s = 1.0;
  // Transit waviness: `noise_terms` sinusoids per axis of [min, max] Hz with random phases,
  // together at most max_path_noise_m horizontally (half that vertically).
  double max_path_noise_m = 0.01;
  int noise_terms = 3;
  double min_noise_hz = 0.2, max_noise_hz = 0.9;
};

// A smooth offset of a transit's TCP path, zero at both of its ends.
struct PathNoise {
  struct Term {
    Eigen::Vector3d amplitude_m = Eigen::Vector3d::Zero();
    double frequency_hz = 0.0;
    Eigen::Vector3d phase_rad = Eigen::Vector3d::Zero();
  };
  std::vector<Term> terms;
  // The offset (m, world frame) at time t (s) into the transit, at progress s in [0, 1]: the
  // sinusoids' sum times sin²(π s), which fades in and out.
  Eigen::Vector3d Offset(double t_s, double progress) const;
};

class HumanStyle final {
 public:
  explicit HumanStyle(std::uint64_t episode_seed, const HumanStyleOptions& options = {});

  // Drawn once per episode.
  double speed_scale() const { return speed_scale_; }
  double hover_m() const { return hover_m_; }

  // Drawn per call.
  Eigen::Vector2d ApproachOffset();  // m, world x-y
  double Pause();                    // s; 0: no pause here
  PathNoise TransitNoise();

  const HumanStyleOptions& options() const { return options_; }

 private:
  double Uniform(double lo, double hi);  // [lo, hi)

  HumanStyleOptions options_;
  std::mt19937_64 rng_;
  double speed_scale_ = 1.0;
  double hover_m_ = 0.12;
};

}  // namespace tts::controllers::expert
