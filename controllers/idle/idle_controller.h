#pragma once
// Holds the arm where it started and the gripper open: the floor of every table.

#include "controllers/controller.h"

namespace tts::controllers {

class IdleController final : public Controller {
 public:
  ControllerSpecs specs() const override;
  void Reset(const EpisodeInfo& episode, const GroundTruth* ground_truth) override;
  Action Step(const Observation& observation, StepReport* report) override;

 private:
  bool has_pose_ = false;
  Action hold_;
};

}  // namespace tts::controllers
