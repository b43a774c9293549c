#pragma once
// Noise injection for demonstrations (DART, Laskey et al. 2017): the demonstrator's TCP targets
// are sent to the robot with an offset correlated over a second, while the demo records the demonstrator's
// own (clean) targets as the actions. The robot so visits states beside the demonstrated path,
// and their labels point back to it: what a cloned policy needs to recover from its own drift.
// The offset is an Ornstein-Uhlenbeck process per axis (stationary standard deviation sigma,
// time constant tau; z at half of sigma), clipped at 2 sigma, drawn from the episode seed, and
// zero while the gripper moves (a grasp or a release happens where the demonstrator meant).

#include <random>

#include "controllers/controller.h"

namespace tts::collect {

class NoisyDemonstrator final : public controllers::Controller {
 public:
  NoisyDemonstrator(controllers::Controller* demonstrator, double sigma_m, double tau_s = 1.0);

  controllers::ControllerSpecs specs() const override { return inner_->specs(); }
  void Reset(const controllers::EpisodeInfo& episode, const controllers::GroundTruth* ground_truth) override;
  controllers::Action Step(const controllers::Observation& observation, controllers::StepReport* report) override;

  // The demonstrator's own action of the last step (what the demo records).
  const controllers::Action& clean_action() const { return clean_; }

 private:
  controllers::Controller* inner_;
  double sigma_m_, tau_s_;
  std::mt19937_64 rng_;
  Eigen::Vector3d offset_ = Eigen::Vector3d::Zero();
  controllers::Action clean_;
};

}  // namespace tts::collect
