#include "harness/collect/noisy_demonstrator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tts::collect {

NoisyDemonstrator::NoisyDemonstrator(controllers::Controller* demonstrator, double sigma_m, double tau_s)
    : inner_(demonstrator), sigma_m_(sigma_m), tau_s_(tau_s) {
  if (!(sigma_m >= 0 && sigma_m <= 0.05)) throw std::invalid_argument("action noise: sigma must be in [0, 0.05] m");
  if (!(tau_s > 0)) throw std::invalid_argument("action noise: the time constant must be positive");
}

void NoisyDemonstrator::Reset(const controllers::EpisodeInfo& episode, const controllers::GroundTruth* ground_truth) {
  rng_.seed(episode.seed ^ 0xda27da27da27ull);
  offset_.setZero();
  inner_->Reset(episode, ground_truth);
}

controllers::Action NoisyDemonstrator::Step(const controllers::Observation& obs, controllers::StepReport* report) {
  clean_ = inner_->Step(obs, report);
  const double dt = 1.0 / inner_->specs().control_rate_hz;
  const double a = std::exp(-dt / tau_s_);
  std::normal_distribution<double> n(0.0, 1.0);
  const Eigen::Vector3d scale(sigma_m_, sigma_m_, 0.5 * sigma_m_);
  for (int i = 0; i < 3; ++i) {
    offset_[i] = a * offset_[i] + std::sqrt(1 - a * a) * scale[i] * n(rng_);
    offset_[i] = std::clamp(offset_[i], -2 * scale[i], 2 * scale[i]);
  }
  controllers::Action noisy = clean_;
  if (!obs.robot.gripper_busy) noisy.base_T_tcp_target.translation() += offset_;
  return noisy;
}

}  // namespace tts::collect
