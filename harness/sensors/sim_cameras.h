#pragma once
// The simulated cameras of a world: renders every CameraSpec of the world's current state.

#include <memory>
#include <vector>

#include "harness/sensors/camera_spec.h"
#include "harness/world/world.h"
#include "robots/camera_source.h"

namespace tts::render {
class Renderer;
}

namespace tts::sensors {

class SimCameras final : public robots::CameraSource {
 public:
  // Throws std::out_of_range if a mount link is not a link of the world's robot.
  SimCameras(const world::World* world, std::vector<CameraSpec> cameras);
  ~SimCameras() override;

  const std::vector<robots::CameraFrame>& Capture() override;
  // Whether frames carry instance segmentation (the perception stand-in asks for it).
  void SetSegmentation(bool on);
  // world_T_cam of camera i at the world's current state.
  Eigen::Isometry3d CameraPose(size_t i) const;
  const std::vector<CameraSpec>& cameras() const { return cameras_; }

 private:
  const world::World* world_;
  std::vector<CameraSpec> cameras_;
  std::vector<int> mount_link_;                               // -1 for fixed cameras
  std::vector<std::unique_ptr<render::Renderer>> renderers_;  // one per camera
  std::vector<robots::CameraFrame> frames_;                   // reused by every Capture
};

}  // namespace tts::sensors
