#include "harness/sensors/camera_spec.h"

#include "common/vision/camera_model.h"

namespace tts::sensors {

robots::Intrinsics D435iNativeIntrinsics() { return {1280, 720, 920.0, 920.0, 640.0, 360.0}; }

robots::Intrinsics ScaleIntrinsics(const robots::Intrinsics& native, int width, int height) {
  const double sx = static_cast<double>(width) / native.width;
  const double sy = static_cast<double>(height) / native.height;
  return {width, height, native.fx * sx, native.fy * sy, native.cx * sx, native.cy * sy};
}

std::vector<CameraSpec> DefaultCameras(int width, int height, const std::string& wrist_mount_link) {
  const robots::Intrinsics K = ScaleIntrinsics(D435iNativeIntrinsics(), width, height);
  CameraSpec third;
  third.name = "third_person";
  third.K = K;
  third.mount_T_cam = vision::LookAt({1.3, 0.55, 0.95}, {0.42, 0.0, 0.22});
  CameraSpec wrist;
  wrist.name = "eye_in_hand";
  wrist.K = K;
  wrist.mount_link = wrist_mount_link;
  // In the hand frame: on the hand body's -x side (toward the robot at the ready pose),
  // looking down the hand's z toward a point below the fingertips; image up is the hand's
  // -x, so the fingertips sit at the bottom of the image with what is under them.
  wrist.mount_T_cam = vision::LookAt({-0.065, 0.0, 0.04}, {0.0, 0.0, 0.22}, -Eigen::Vector3d::UnitX());
  wrist.near_m = 0.005;
  return {third, wrist};
}

}  // namespace tts::sensors
