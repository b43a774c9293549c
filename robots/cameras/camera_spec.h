#pragma once
// What a camera of a rig is, in simulation or on hardware: its name, where it is mounted, its
// intrinsics at the sensor's native size, the size of the images it delivers, and optional
// sensor noise. The same schema holds the simulated rig of a scene and a real robot's
// calibrated cameras (robots/cameras/camera_rig_yaml.h reads and writes it).
//
// Output size: images come out at width × height. A different aspect than the native one is a
// centre crop to that aspect followed by a uniform resize, never a per-axis stretch, so pixels
// stay square (fx = fy stays fx = fy). Pixel coordinates put the centre of pixel (i, j) at
// (i + 0.5, j + 0.5) (common/vision/camera_model.h).

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "robots/camera_frame.h"

namespace tts::robots {

// The mount of a camera fixed in the world (mount_T_cam is then world_T_cam).
inline constexpr const char* kWorldMount = "world";
// The mount of a camera on the hand, whatever embodiment carries it: the hand's camera link
// (panda_hand on the Panda, hand_wrist_camera on the human hand).
inline constexpr const char* kHandMount = "hand";

// Sensor noise, off (all zero) by default; drawn from the episode seed when on.
struct CameraNoise {
  double rgb_std = 0.0;  // Gaussian noise added to each colour channel, in 8-bit levels
  // D435i-like depth noise: Gaussian with standard deviation depth_std_per_m2 · z² (m), z in m.
  double depth_std_per_m2 = 0.0;
  // Probability that a pixel on a depth edge (a neighbour differs by more than
  // depth_edge_jump_m) reads 0, as stereo depth has holes at object boundaries.
  double depth_edge_hole_probability = 0.0;
  double depth_edge_jump_m = 0.02;

  bool any() const { return rgb_std > 0 || depth_std_per_m2 > 0 || depth_edge_hole_probability > 0; }
};

struct CameraSpec {
  std::string name;                 // e.g. "third_person", "eye_in_hand"
  std::string mount = kWorldMount;  // kWorldMount, kHandMount or a link of the robot's URDF
  // The camera frame (OpenCV: x right, y down, z forward) in the mount's frame.
  Eigen::Isometry3d mount_T_cam = Eigen::Isometry3d::Identity();
  Intrinsics native;  // at the sensor's native size (native.width × native.height)
  int width = 128;    // output size, px
  int height = 128;
  double near_m = 0.01;  // clipping planes of the simulated camera
  double far_m = 5.0;
  CameraNoise noise;

  // Intrinsics of the output images (centre crop to the output aspect, then a uniform resize).
  Intrinsics K() const;
};

// A RealSense D435i colour stream at its native 1280×720: fx = fy = 920 px gives 69.6° × 42.8°
// of view, the datasheet's 69° × 42°.
Intrinsics D435iNativeIntrinsics();

// `native` as seen in width × height images: the native image cropped at its centre to the
// output aspect, then resized uniformly. Throws std::invalid_argument for non-positive sizes.
Intrinsics CropResizeIntrinsics(const Intrinsics& native, int width, int height);

// The default rig of the harness, at width × height: a fixed third-person camera framing the
// task workspace (x 0.25–0.72 m, y ±0.33 m in front of the robot) and an eye-in-hand camera on
// the hand beside the fingers, looking past them (the fingertips at the bottom of its image
// and what lies under them). docs/cameras.md has the numbers and pictures.
std::vector<CameraSpec> DefaultCameraRig(int width = 128, int height = 128);

// Every camera's output size set to width × height (the size a controller or a dataset asks
// for); intrinsics follow by crop and resize.
void SetOutputSize(std::vector<CameraSpec>* rig, int width, int height);

}  // namespace tts::robots
