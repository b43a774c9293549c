#pragma once
// What a simulated camera is: resolution, intrinsics and where it is mounted.

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "robots/camera_frame.h"

namespace tts::sensors {

// Intrinsics of a RealSense D435i colour stream at its native 1280×720: fx = fy = 920 px
// gives 69.6° × 42.8° of view, the datasheet's 69° × 42°.
robots::Intrinsics D435iNativeIntrinsics();

// The native intrinsics resized to width × height, as resizing the native image would
// (each axis scaled on its own: 128×128 squeezes the 16:9 view as learning pipelines do).
robots::Intrinsics ScaleIntrinsics(const robots::Intrinsics& native, int width, int height);

struct CameraSpec {
  std::string name;
  robots::Intrinsics K;
  // Empty: fixed, and mount_T_cam is world_T_cam. Otherwise the URDF link the camera rides on
  // and mount_T_cam is link_T_cam. Camera frame as OpenCV (x right, y down, z forward).
  std::string mount_link;
  Eigen::Isometry3d mount_T_cam = Eigen::Isometry3d::Identity();
  double near_m = 0.01;
  double far_m = 5.0;
  bool segmentation = true;
};

// The two cameras of the harness at width × height: a fixed third-person view of the table
// from the front right, and an eye-in-hand camera beside the Franka Hand looking past the
// fingers (it sees the fingertips at the bottom of its image and what lies under them),
// mounted on `wrist_mount_link` (a link placed as panda_hand is relative to the TCP: the
// human hand's hand_wrist_camera).
std::vector<CameraSpec> DefaultCameras(int width, int height, const std::string& wrist_mount_link = "panda_hand");

}  // namespace tts::sensors
