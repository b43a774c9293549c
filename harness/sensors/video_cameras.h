#pragma once
// Real cameras as a CameraSource (issue 14, item 6, RGB part): one OpenCV VideoCapture per
// camera of a rig — a V4L2 device ("/dev/video0", or its index "0"), a GStreamer pipeline (any
// source with a '!', ending in appsink), or a video file (looped at its end: how tests and
// replays drive it). Each frame is converted to RGB, centre-cropped to the rig's output aspect
// and resized uniformly to its output size, the same crop and resize the rig's intrinsics
// describe (CameraSpec::K), so a calibrated rig YAML gives the frames' K. No depth (an RGB
// camera; an RGB-D source through librealsense2 is not done) and no segmentation.
//
// Poses: the hardware path's world frame is the robot base; a camera mounted on the world has
// its calibrated pose, one on the hand (or a link) is posed through `base_T_mount`, called at
// every Capture with the camera's mount ("hand" or a link name).
//
// The camera file (`tts run --backend franka --cameras FILE`):
//
//   cameras:            # optional: the rig, the schema of docs/cameras.md (on the default rig)
//     width: 128
//     height: 128
//     rig: [...]        # the calibrated intrinsics and extrinsics
//   sources:            # which device feeds which camera of the rig, by name; every camera
//     third_person: /dev/video0
//     eye_in_hand: "v4l2src device=/dev/video2 ! videoconvert ! appsink"

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "robots/camera_source.h"
#include "robots/cameras/camera_spec.h"

namespace tts::sensors {

struct VideoCameraRig {
  std::vector<robots::CameraSpec> rig;
  std::vector<std::string> sources;  // one per camera of `rig`, in its order
};

// Reads a camera file (above). Throws config::ConfigError naming the file and the key: a camera
// without a source, a source for no camera, an unknown key.
VideoCameraRig LoadVideoCameraRig(const std::string& path);

class VideoCameras final : public robots::CameraSource {
 public:
  using MountPose = std::function<Eigen::Isometry3d(const std::string& mount)>;
  // Opens every source; throws std::runtime_error naming the camera and the source if one
  // cannot be opened.
  VideoCameras(VideoCameraRig rig, MountPose base_T_mount);
  ~VideoCameras() override;
  VideoCameras(const VideoCameras&) = delete;
  VideoCameras& operator=(const VideoCameras&) = delete;

  // Throws std::runtime_error naming the camera if a device gives no frame.
  const std::vector<robots::CameraFrame>& Capture() override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tts::sensors
