#include "harness/sensors/sim_cameras.h"

#include <stdexcept>

#include "harness/render/renderer.h"
#include "harness/sensors/camera_noise.h"
#include "robots/bullet/bullet_robot.h"

namespace tts::sensors {

SimCameras::SimCameras(const world::World* world, std::vector<robots::CameraSpec> cameras)
    : world_(world), cameras_(std::move(cameras)) {
  const robots::RobotDescription& robot = world_->robot().description();
  for (const robots::CameraSpec& c : cameras_) {
    if (c.mount == robots::kWorldMount) {
      mount_link_.push_back(-1);
    } else {
      const std::string link = c.mount == robots::kHandMount ? world_->config().hand_links.camera_mount : c.mount;
      try {
        mount_link_.push_back(robot.LinkIndex(link));
      } catch (const std::out_of_range&) {
        throw std::out_of_range("camera '" + c.name + "': mount '" + c.mount + "' is not a link of the robot " +
                                world_->config().robot_urdf);
      }
    }
    renderers_.push_back(std::make_unique<render::Renderer>(c.width, c.height));
  }
}

SimCameras::~SimCameras() = default;

void SimCameras::SetSegmentation(bool on) { segmentation_ = on; }

void SimCameras::SetRobotHidden(bool hidden) { robot_hidden_ = hidden; }

void SimCameras::SeedNoise(uint64_t seed) { noise_rng_.seed(seed); }

Eigen::Isometry3d SimCameras::CameraPose(size_t i) const {
  const robots::CameraSpec& c = cameras_.at(i);
  if (mount_link_[i] < 0) return c.mount_T_cam;
  return world_->robot().LinkPose(mount_link_[i]) * c.mount_T_cam;
}

const std::vector<robots::CameraFrame>& SimCameras::Capture() {
  std::vector<render::RenderShape> shapes;
  for (const world::VisualShape& s : world_->VisualShapes()) {
    if (robot_hidden_ && world_->EntityById(s.id).kind == world::EntityKind::kRobotLink) continue;
    shapes.push_back({s.geometry, s.world_T_shape, s.rgba, s.id});
  }
  frames_.resize(cameras_.size());
  for (size_t i = 0; i < cameras_.size(); ++i) {
    const robots::CameraSpec& c = cameras_[i];
    render::Camera camera{c.K(), CameraPose(i), c.near_m, c.far_m};
    renderers_[i]->RenderInto(camera, shapes, segmentation_, frames_[i]);
    frames_[i].name = c.name;
    if (c.noise.any()) ApplyCameraNoise(c.noise, &noise_rng_, &frames_[i]);
  }
  return frames_;
}

}  // namespace tts::sensors
