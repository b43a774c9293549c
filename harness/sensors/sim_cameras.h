#pragma once
// The simulated cameras of a world: renders every camera of a rig (robots/cameras/camera_spec.h)
// at the world's current state, with the rig's sensor noise when it asks for any.

#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include "harness/world/world.h"
#include "robots/camera_source.h"
#include "robots/cameras/camera_spec.h"

namespace tts::render {
class Renderer;
}

namespace tts::sensors {

class SimCameras final : public robots::CameraSource {
 public:
  // A camera mounted on kHandMount rides on the world's hand camera link
  // (WorldConfig::hand_links.camera_mount). Throws std::out_of_range naming the camera if a
  // mount is not a link of the world's robot.
  SimCameras(const world::World* world, std::vector<robots::CameraSpec> cameras);
  ~SimCameras() override;

  const std::vector<robots::CameraFrame>& Capture() override;
  // Whether frames carry instance segmentation (the perception stand-in asks for it).
  void SetSegmentation(bool on);
  // Leaves the robot out of the images (to measure how the scene is framed, docs/cameras.md).
  void SetRobotHidden(bool hidden);
  // Seeds the sensor noise (from the episode seed); without it the noise generator starts
  // from a fixed seed.
  void SeedNoise(uint64_t seed);
  // world_T_cam of camera i at the world's current state.
  Eigen::Isometry3d CameraPose(size_t i) const;
  const std::vector<robots::CameraSpec>& cameras() const { return cameras_; }

 private:
  const world::World* world_;
  std::vector<robots::CameraSpec> cameras_;
  std::vector<int> mount_link_;  // -1 for fixed cameras
  bool segmentation_ = true;
  bool robot_hidden_ = false;
  std::mt19937_64 noise_rng_{0};
  std::vector<std::unique_ptr<render::Renderer>> renderers_;  // one per camera
  std::vector<robots::CameraFrame> frames_;                   // reused by every Capture
};

}  // namespace tts::sensors
