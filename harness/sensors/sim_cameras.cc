#include "harness/sensors/sim_cameras.h"

#include "harness/render/renderer.h"
#include "robots/bullet/bullet_robot.h"

namespace tts::sensors {

SimCameras::SimCameras(const world::World* world, std::vector<CameraSpec> cameras)
    : world_(world), cameras_(std::move(cameras)) {
  for (const CameraSpec& c : cameras_) {
    mount_link_.push_back(c.mount_link.empty() ? -1 : world_->robot().description().LinkIndex(c.mount_link));
    renderers_.push_back(std::make_unique<render::Renderer>(c.K.width, c.K.height));
  }
}

SimCameras::~SimCameras() = default;

void SimCameras::SetSegmentation(bool on) {
  for (CameraSpec& c : cameras_) c.segmentation = on;
}

Eigen::Isometry3d SimCameras::CameraPose(size_t i) const {
  const CameraSpec& c = cameras_.at(i);
  if (mount_link_[i] < 0) return c.mount_T_cam;
  return world_->robot().LinkPose(mount_link_[i]) * c.mount_T_cam;
}

const std::vector<robots::CameraFrame>& SimCameras::Capture() {
  std::vector<render::RenderShape> shapes;
  for (const world::VisualShape& s : world_->VisualShapes())
    shapes.push_back({s.geometry, s.world_T_shape, s.rgba, s.id});
  frames_.resize(cameras_.size());
  for (size_t i = 0; i < cameras_.size(); ++i) {
    const CameraSpec& c = cameras_[i];
    render::Camera camera{c.K, CameraPose(i), c.near_m, c.far_m};
    renderers_[i]->RenderInto(camera, shapes, c.segmentation, frames_[i]);
    frames_[i].name = c.name;
  }
  return frames_;
}

}  // namespace tts::sensors
