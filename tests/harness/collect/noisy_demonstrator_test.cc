// DART noise: the robot is sent the demonstrator's target plus a bounded offset correlated over
// its time constant, drawn from the episode seed (the same seed gives the same offsets); the
// clean target is kept for the demo, and nothing is added while the gripper moves.

#include <gtest/gtest.h>

#include "harness/collect/noisy_demonstrator.h"

namespace tts::collect {
namespace {

class Still final : public controllers::Controller {
 public:
  controllers::ControllerSpecs specs() const override { return {}; }
  void Reset(const controllers::EpisodeInfo&, const controllers::GroundTruth*) override {}
  controllers::Action Step(const controllers::Observation&, controllers::StepReport*) override {
    controllers::Action a;
    a.base_T_tcp_target.translation() = Eigen::Vector3d(0.5, 0.0, 0.3);
    return a;
  }
};

std::vector<Eigen::Vector3d> Offsets(uint64_t seed, int steps, bool busy_at_10 = false) {
  Still still;
  NoisyDemonstrator noisy(&still, 0.01);
  noisy.Reset({"s", "i", seed, 10}, nullptr);
  std::vector<Eigen::Vector3d> out;
  for (int k = 0; k < steps; ++k) {
    controllers::Observation obs;
    obs.robot.gripper_busy = busy_at_10 && k == 10;
    controllers::StepReport r;
    const controllers::Action a = noisy.Step(obs, &r);
    EXPECT_EQ(noisy.clean_action().base_T_tcp_target.translation(), Eigen::Vector3d(0.5, 0.0, 0.3));
    out.push_back(a.base_T_tcp_target.translation() - Eigen::Vector3d(0.5, 0.0, 0.3));
  }
  return out;
}

TEST(NoisyDemonstrator, BoundedSlowOffsetsFromTheSeed) {
  const auto a = Offsets(7, 600), b = Offsets(7, 600), c = Offsets(8, 600);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  double sum_sq = 0, lag1 = 0;
  for (size_t k = 0; k < a.size(); ++k) {
    EXPECT_LE(std::abs(a[k].x()), 0.02 + 1e-12);
    EXPECT_LE(std::abs(a[k].z()), 0.01 + 1e-12);
    sum_sq += a[k].x() * a[k].x();
    if (k > 0) lag1 += a[k].x() * a[k - 1].x();
  }
  const double rms = std::sqrt(sum_sq / a.size());
  EXPECT_GT(rms, 0.004);  // about sigma = 1 cm over 40 s
  EXPECT_LT(rms, 0.016);
  // Correlated over the 1 s time constant: step to step exp(-1/15) = 0.94.
  EXPECT_GT(lag1 / sum_sq, 0.85);
  // Nothing while the gripper moves.
  EXPECT_EQ(Offsets(7, 11, true)[10], Eigen::Vector3d::Zero());
}

TEST(NoisyDemonstrator, RefusesNoiseOutsideItsRange) {
  Still still;
  EXPECT_THROW(NoisyDemonstrator(&still, -0.01), std::invalid_argument);
  EXPECT_THROW(NoisyDemonstrator(&still, 0.2), std::invalid_argument);
}

}  // namespace
}  // namespace tts::collect
