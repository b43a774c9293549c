#pragma once
// GroundTruth (controllers/ground_truth.h) of a simulated episode, for privileged controllers:
// object poses and masses from the world, goal and relations from the scenario's task, and
// arm collision checks against the current scene for motion planning.

#include <memory>

#include "controllers/ground_truth.h"
#include "harness/world/world.h"

namespace tts::scenarios {
class Task;
}

namespace tts::episode {

class SimGroundTruth final : public controllers::GroundTruth {
 public:
  SimGroundTruth(const world::World* world, const scenarios::Task* task);
  ~SimGroundTruth() override;

  Eigen::Isometry3d world_T_base() const override;
  std::vector<controllers::ObjectTruth> Objects() const override;
  controllers::ObjectTruth Object(const std::string& name) const override;
  std::vector<relations::Triplet> Goal() const override;
  std::vector<relations::Triplet> Relations() const override;
  bool ArmCollisionFree(const Eigen::Matrix<double, 7, 1>& q, const std::vector<std::string>& ignore) const override;

 private:
  struct Impl;
  const world::World* world_;
  const scenarios::Task* task_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tts::episode
