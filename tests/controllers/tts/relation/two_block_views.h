#pragma once
// Two 16x16 camera views with a red block (segmentation id 1, top left) and a blue block
// (id 2, bottom right), both 2 m away, perceived by the stand-in: inputs for monitor tests.

#include <vector>

#include "controllers/tts/perception/perception_stand_in.h"
#include "robots/camera_frame.h"

namespace tts::relation::testing {

inline std::vector<robots::CameraFrame> TwoBlockViews() {
  std::vector<robots::CameraFrame> views(2);
  for (auto& f : views) {
    f.rgb = robots::RgbImage(16, 16);
    f.depth_m = robots::DepthImage(16, 16);
    f.segmentation = robots::SegmentationImage(16, 16);
    f.K = {16, 16, 10.0, 10.0, 8.0, 8.0};
    f.world_T_cam = Eigen::Isometry3d(Eigen::Translation3d(0, 0, 5));
    for (int v = 2; v < 6; ++v) {
      for (int u = 2; u < 6; ++u) {
        f.segmentation.at(u, v) = 1;
        f.segmentation.at(u + 8, v + 8) = 2;
        f.rgb.at(u, v, 0) = 200;
        f.rgb.at(u + 8, v + 8, 2) = 200;
        f.depth_m.at(u, v) = 2.0f;
        f.depth_m.at(u + 8, v + 8) = 2.1f;
      }
    }
  }
  return views;
}

inline std::vector<std::vector<perception::InstanceView>> PerceiveTwoBlocks(
    const std::vector<robots::CameraFrame>& views) {
  perception::PerceptionStandIn perception({}, 1);
  const perception::LabelMap labels = {{1, "red_block"}, {2, "blue_block"}};
  std::vector<std::vector<perception::InstanceView>> instances;
  for (const auto& v : views) instances.push_back(perception.Perceive(v, labels));
  return instances;
}

}  // namespace tts::relation::testing
