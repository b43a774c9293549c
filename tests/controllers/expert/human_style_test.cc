// The human style's draws: within their ranges, the same for the same seed, different for
// another seed; transit noise smooth and zero at both ends.

#include "controllers/expert/human_style.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace tts::controllers::expert {
namespace {

// Every draw of one episode's style, in the order the expert would ask.
std::vector<double> Draws(std::uint64_t seed) {
  HumanStyle s(seed);
  std::vector<double> out{s.speed_scale(), s.hover_m()};
  for (int i = 0; i < 5; ++i) {
    const Eigen::Vector2d o = s.ApproachOffset();
    out.insert(out.end(), {o.x(), o.y(), s.Pause()});
    const PathNoise n = s.TransitNoise();
    for (double t : {0.3, 1.1, 2.0}) {
      const Eigen::Vector3d p = n.Offset(t, t / 2.5);
      out.insert(out.end(), {p.x(), p.y(), p.z()});
    }
  }
  return out;
}

TEST(HumanStyle, SameSeedSameDrawsOtherSeedOtherDraws) {
  EXPECT_EQ(Draws(3000), Draws(3000));
  EXPECT_NE(Draws(3000), Draws(3001));
  EXPECT_NE(Draws(3000)[0], Draws(5000)[0]);
}

TEST(HumanStyle, DrawsStayWithinTheirRanges) {
  const HumanStyleOptions o;
  int pauses = 0, boundaries = 0;
  double smallest_speed = 10, largest_speed = 0;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    HumanStyle s(seed, o);
    smallest_speed = std::min(smallest_speed, s.speed_scale());
    largest_speed = std::max(largest_speed, s.speed_scale());
    EXPECT_GE(s.speed_scale(), o.min_speed_scale);
    EXPECT_LT(s.speed_scale(), o.max_speed_scale);
    EXPECT_GE(s.hover_m(), o.min_hover_m);
    EXPECT_LT(s.hover_m(), o.max_hover_m);
    const double offset = s.ApproachOffset().norm();
    EXPECT_GE(offset, 0.3 * o.max_approach_offset_m - 1e-12);
    EXPECT_LE(offset, o.max_approach_offset_m + 1e-12);
    for (int i = 0; i < 5; ++i, ++boundaries) {
      const double p = s.Pause();
      if (p > 0) {
        ++pauses;
        EXPECT_GE(p, o.min_pause_s);
        EXPECT_LT(p, o.max_pause_s);
      }
    }
  }
  EXPECT_LT(smallest_speed, 0.7);
  EXPECT_GT(largest_speed, 1.2);
  const double rate = static_cast<double>(pauses) / boundaries;
  EXPECT_NEAR(rate, o.pause_probability, 0.07) << "pauses at " << rate << " of the boundaries";
}

TEST(HumanStyle, TransitNoiseIsSmallSmoothAndZeroAtTheEnds) {
  HumanStyle s(42);
  for (int k = 0; k < 20; ++k) {
    const PathNoise n = s.TransitNoise();
    const double duration = 3.0;
    EXPECT_LT(n.Offset(0.0, 0.0).norm(), 1e-15);
    EXPECT_LT(n.Offset(duration, 1.0).norm(), 1e-15);
    Eigen::Vector3d previous = Eigen::Vector3d::Zero();
    for (int i = 1; i <= 300; ++i) {
      const double t = duration * i / 300;
      const Eigen::Vector3d p = n.Offset(t, t / duration);
      EXPECT_LE(p.head<2>().cwiseAbs().maxCoeff(), 0.01 + 1e-12);
      EXPECT_LE(std::abs(p.z()), 0.005 + 1e-12);
      EXPECT_LT((p - previous).norm(), 0.0015) << "smooth: at most ~0.15 m/s of added speed";
      previous = p;
    }
  }
}

}  // namespace
}  // namespace tts::controllers::expert
