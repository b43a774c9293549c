#pragma once
// What a camera gives a controller: colour, metric depth, optionally instance segmentation,
// with its intrinsics and pose. Images are row-major, row 0 at the top, like OpenCV.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>

namespace tts::robots {

template <typename T, int kChannels>
struct Image {
  int width = 0;
  int height = 0;
  std::vector<T> data;  // width * height * kChannels, row-major from the top row

  Image() = default;
  Image(int w, int h) : width(w), height(h), data(static_cast<size_t>(w) * h * kChannels) {}
  T& at(int u, int v, int c = 0) { return data[(static_cast<size_t>(v) * width + u) * kChannels + c]; }
  const T& at(int u, int v, int c = 0) const { return data[(static_cast<size_t>(v) * width + u) * kChannels + c]; }
  bool empty() const { return data.empty(); }
};

using RgbImage = Image<uint8_t, 3>;
// Depth along the optical axis (z in the camera frame), metres; 0 where nothing was hit.
using DepthImage = Image<float, 1>;
// Instance ids; kBackgroundId where nothing was hit.
using SegmentationImage = Image<uint16_t, 1>;
constexpr uint16_t kBackgroundId = 0;

// Pinhole intrinsics in pixels. Camera frame as OpenCV: x right, y down, z forward.
struct Intrinsics {
  int width = 0;
  int height = 0;
  double fx = 0, fy = 0, cx = 0, cy = 0;
};

struct CameraFrame {
  std::string name;  // "third_person" or "eye_in_hand"
  RgbImage rgb;
  DepthImage depth_m;
  SegmentationImage segmentation;  // empty unless asked for
  Intrinsics K;
  Eigen::Isometry3d world_T_cam = Eigen::Isometry3d::Identity();
};

}  // namespace tts::robots
