#include "common/vision/camera_model.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace tts::vision {

Eigen::Matrix4d ClipFromCamera(const robots::Intrinsics& K, double near_m, double far_m) {
  if (!(K.fx > 0 && K.fy > 0) || K.width <= 0 || K.height <= 0) {
    throw std::invalid_argument(
        "ClipFromCamera: expected fx, fy > 0 and a positive image size, got fx=" + std::to_string(K.fx) +
        " fy=" + std::to_string(K.fy) + " size " + std::to_string(K.width) + "x" + std::to_string(K.height));
  }
  if (!(near_m > 0 && far_m > near_m)) {
    throw std::invalid_argument("ClipFromCamera: expected 0 < near < far, got near=" + std::to_string(near_m) +
                                " far=" + std::to_string(far_m));
  }
  const double w = K.width, h = K.height;
  // x_ndc = 2u/w - 1 with u = fx x/z + cx, and clip w = z; likewise for y with v.
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
  P(0, 0) = 2.0 * K.fx / w;
  P(0, 2) = 2.0 * K.cx / w - 1.0;
  P(1, 1) = 2.0 * K.fy / h;
  P(1, 2) = 2.0 * K.cy / h - 1.0;
  P(2, 2) = (far_m + near_m) / (far_m - near_m);
  P(2, 3) = -2.0 * far_m * near_m / (far_m - near_m);
  P(3, 2) = 1.0;
  return P;
}

Eigen::Vector2d ProjectFromCamera(const robots::Intrinsics& K, const Eigen::Vector3d& p_cam) {
  return {K.fx * p_cam.x() / p_cam.z() + K.cx, K.fy * p_cam.y() / p_cam.z() + K.cy};
}

Eigen::Vector2d Project(const robots::Intrinsics& K, const Eigen::Isometry3d& world_T_cam,
                        const Eigen::Vector3d& p_world) {
  return ProjectFromCamera(K, world_T_cam.inverse() * p_world);
}

double Depth(const Eigen::Isometry3d& world_T_cam, const Eigen::Vector3d& p_world) {
  return (world_T_cam.inverse() * p_world).z();
}

Eigen::Vector3d Unproject(const robots::Intrinsics& K, const Eigen::Isometry3d& world_T_cam, const Eigen::Vector2d& uv,
                          double depth_m) {
  const Eigen::Vector3d p_cam((uv.x() - K.cx) / K.fx * depth_m, (uv.y() - K.cy) / K.fy * depth_m, depth_m);
  return world_T_cam * p_cam;
}

std::optional<Eigen::Vector2i> PixelOf(const robots::Intrinsics& K, const Eigen::Vector2d& uv) {
  const double u = std::floor(uv.x()), v = std::floor(uv.y());
  if (!(u >= 0 && u < K.width && v >= 0 && v < K.height)) return std::nullopt;
  return Eigen::Vector2i(static_cast<int>(u), static_cast<int>(v));
}

Eigen::Isometry3d LookAt(const Eigen::Vector3d& eye_world, const Eigen::Vector3d& target_world,
                         const Eigen::Vector3d& up_world) {
  const Eigen::Vector3d z = target_world - eye_world;
  const Eigen::Vector3d x = z.cross(up_world);  // image right; y = z x x points image-down
  if (z.norm() < 1e-12 || x.norm() < 1e-9 * z.norm() * up_world.norm()) {
    throw std::invalid_argument("LookAt: expected a viewing direction not parallel to up_world");
  }
  Eigen::Matrix3d R;
  R.col(2) = z.normalized();
  R.col(0) = x.normalized();
  R.col(1) = R.col(2).cross(R.col(0));
  Eigen::Isometry3d world_T_cam = Eigen::Isometry3d::Identity();
  world_T_cam.linear() = R;
  world_T_cam.translation() = eye_world;
  return world_T_cam;
}

}  // namespace tts::vision
