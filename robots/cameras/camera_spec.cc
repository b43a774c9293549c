#include "robots/cameras/camera_spec.h"

#include <stdexcept>

#include "common/vision/camera_model.h"

namespace tts::robots {

Intrinsics D435iNativeIntrinsics() { return {1280, 720, 920.0, 920.0, 640.0, 360.0}; }

Intrinsics CropResizeIntrinsics(const Intrinsics& native, int width, int height) {
  if (native.width <= 0 || native.height <= 0 || width <= 0 || height <= 0)
    throw std::invalid_argument("CropResizeIntrinsics: expected positive sizes, got native " +
                                std::to_string(native.width) + "x" + std::to_string(native.height) + " and output " +
                                std::to_string(width) + "x" + std::to_string(height));
  // The largest centred window of the output's aspect, in native pixels.
  const double aspect = static_cast<double>(width) / height;
  double crop_w = native.width, crop_h = native.height;
  if (crop_w / crop_h > aspect)
    crop_w = crop_h * aspect;
  else
    crop_h = crop_w / aspect;
  const double x0 = (native.width - crop_w) / 2, y0 = (native.height - crop_h) / 2;
  const double s = width / crop_w;  // == height / crop_h
  return {width, height, native.fx * s, native.fy * s, (native.cx - x0) * s, (native.cy - y0) * s};
}

Intrinsics CameraSpec::K() const { return CropResizeIntrinsics(native, width, height); }

std::vector<CameraSpec> DefaultCameraRig(int width, int height) {
  CameraSpec third;
  third.name = "third_person";
  third.mount = kWorldMount;
  third.mount_T_cam = vision::LookAt({0.574, -0.218, 0.798}, {0.539, -0.025, 0.0});
  third.native = D435iNativeIntrinsics();
  CameraSpec wrist;
  wrist.name = "eye_in_hand";
  wrist.mount = kHandMount;
  // In the hand frame: 7 cm out on the hand body's -x side (toward the robot at the ready
  // pose) at the flange's height, looking down the hand's z toward a point 15 cm below the
  // fingertips; image up is the hand's -x. The open fingertips (±4 cm, 11 cm down) fall at
  // about ±18° across and 17° below the image centre, inside the square crop's ±21°, so they
  // sit in the bottom corners with what is under them between.
  wrist.mount_T_cam = vision::LookAt({-0.07, 0.0, 0.0}, {0.0, 0.0, 0.25}, -Eigen::Vector3d::UnitX());
  wrist.native = D435iNativeIntrinsics();
  wrist.near_m = 0.005;
  std::vector<CameraSpec> rig{third, wrist};
  SetOutputSize(&rig, width, height);
  return rig;
}

void SetOutputSize(std::vector<CameraSpec>* rig, int width, int height) {
  for (CameraSpec& c : *rig) {
    c.width = width;
    c.height = height;
  }
}

}  // namespace tts::robots
