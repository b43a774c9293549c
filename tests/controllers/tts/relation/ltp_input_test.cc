#include "controllers/tts/relation/ltp_input.h"

#include <gtest/gtest.h>

#include "common/relations/vocabulary.h"
#include "controllers/tts/perception/perception_stand_in.h"

namespace tts::relation {
namespace {

namespace rel = tts::relations;

bool Feasible(const LtpInput& in, const std::string& x, const std::string& y, const std::string& r) {
  const int n = in.size(), R = static_cast<int>(rel::Vocabulary().size());
  return in.feasible[(in.index_of(x) * n + in.index_of(y)) * R + rel::Code(r)] != 0;
}

TEST(FeasibilityMask, FollowsThePairKinds) {
  LtpInput in;
  in.labels = {"gripper", "left_pan", "red_block", "right_pan"};
  in.feasible = FeasibilityMask(in.labels);
  EXPECT_TRUE(Feasible(in, "gripper", "red_block", "grasped"));
  EXPECT_TRUE(Feasible(in, "gripper", "red_block", "over"));
  EXPECT_FALSE(Feasible(in, "gripper", "red_block", "on"));
  EXPECT_TRUE(Feasible(in, "left_pan", "right_pan", "lower"));
  EXPECT_FALSE(Feasible(in, "left_pan", "right_pan", "apart"));
  EXPECT_TRUE(Feasible(in, "red_block", "left_pan", "in"));
  EXPECT_FALSE(Feasible(in, "red_block", "left_pan", "grasped"));
  for (const auto& r : rel::Vocabulary()) {
    EXPECT_FALSE(Feasible(in, "red_block", "red_block", r));
    EXPECT_FALSE(Feasible(in, "red_block", "gripper", r));
    EXPECT_FALSE(Feasible(in, "right_pan", "left_pan", r));
    EXPECT_FALSE(Feasible(in, "gripper", "left_pan", r));
  }
}

TEST(BuildLtpInput, OneTokenPerLabelWithCropsAndWorldGeometry) {
  // Two 16x16 views; the block at depth 2 m fills columns 4..7 of rows 4..7 in view 0 only,
  // the gripper a 2x2 patch at depth 1 m in both.
  std::vector<robots::CameraFrame> views(2);
  for (auto& f : views) {
    f.rgb = robots::RgbImage(16, 16);
    f.depth_m = robots::DepthImage(16, 16);
    f.segmentation = robots::SegmentationImage(16, 16);
    f.K = {16, 16, 10.0, 10.0, 8.0, 8.0};
    f.world_T_cam = Eigen::Isometry3d(Eigen::Translation3d(0, 0, 5));
    for (int v = 0; v < 2; ++v)
      for (int u = 0; u < 2; ++u) {
        f.segmentation.at(u, v) = 2;
        f.depth_m.at(u, v) = 1.0f;
      }
  }
  for (int v = 4; v < 8; ++v)
    for (int u = 4; u < 8; ++u) {
      views[0].segmentation.at(u, v) = 1;
      views[0].depth_m.at(u, v) = 2.0f;
      views[0].rgb.at(u, v, 0) = 255;
    }
  perception::PerceptionStandIn p({}, 1);
  const perception::LabelMap labels = {{1, "red_block"}, {2, "gripper"}};
  const std::vector<std::vector<perception::InstanceView>> inst = {p.Perceive(views[0], labels),
                                                                   p.Perceive(views[1], labels)};
  LtpFeatureConfig cfg;
  cfg.crop_px = 8;
  const LtpInput in = BuildLtpInput(views, inst, 0.04, cfg);
  EXPECT_FLOAT_EQ(in.gripper_width_m, 0.04f);
  ASSERT_EQ(in.labels, (std::vector<std::string>{"gripper", "red_block"}));
  EXPECT_EQ(in.kinds, (std::vector<int>{0, 3}));
  EXPECT_EQ(in.crops.size(), 2u * kNumViews * kCropChannels * 8 * 8);
  EXPECT_EQ(in.geometry.size(), 2u * kNumViews * kGeometrySize);
  const float* block_v0 = &in.geometry[(1 * kNumViews + 0) * kGeometrySize];
  const float* block_v1 = &in.geometry[(1 * kNumViews + 1) * kGeometrySize];
  EXPECT_EQ(block_v0[0], 1.0f);  // visible in view 0
  EXPECT_EQ(block_v1[0], 0.0f);  // not in view 1: all zeros
  EXPECT_FLOAT_EQ(block_v0[1], 4.0f / 16);
  EXPECT_FLOAT_EQ(block_v0[6], 2.0f);
  // Centroid: pixel centres 4.5..7.5 around cx 8 -> x = (6 - 8) / 10 * 2 = -0.4; z = 5 + 2.
  EXPECT_NEAR(block_v0[10], -0.4, 1e-5);
  EXPECT_NEAR(block_v0[12], 7.0, 1e-5);
  // The crop's mask channel is set at its centre and the red channel is the block's red.
  const size_t plane = 64, crop0 = (1 * kNumViews + 0) * kCropChannels * plane;
  EXPECT_EQ(in.crops[crop0 + 3 * plane + 4 * 8 + 4], 1.0f);
  EXPECT_EQ(in.crops[crop0 + 0 * plane + 4 * 8 + 4], 1.0f);
  EXPECT_THROW(BuildLtpInput({views[0]}, {inst[0]}, 0.04, cfg), std::invalid_argument);
}

}  // namespace
}  // namespace tts::relation
