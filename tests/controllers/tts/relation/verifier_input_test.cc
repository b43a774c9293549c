#include "controllers/tts/relation/verifier_input.h"

#include <gtest/gtest.h>

#include "common/relations/vocabulary.h"
#include "tests/controllers/tts/relation/two_block_views.h"

namespace tts::relation {
namespace {

TEST(VerifierInput, CropsThePairsUnionBoxWithBothMasksAndRelativeDepth) {
  const auto views = testing::TwoBlockViews();
  const auto instances = testing::PerceiveTwoBlocks(views);
  const LtpInput tokens = BuildLtpInput(views, instances, 0.05, LtpFeatureConfig{});
  const int red = tokens.index_of("red_block"), blue = tokens.index_of("blue_block");
  VerifierFeatureConfig cfg;
  cfg.crop_px = 16;
  cfg.margin = 0;
  const VerifierInput in = BuildVerifierInput(tokens, red, blue, views, instances, cfg);
  EXPECT_EQ(in.subject, "red_block");
  EXPECT_EQ(in.object, "blue_block");
  ASSERT_EQ(in.crops.size(), static_cast<size_t>(kNumViews * kVerifierChannels * 16 * 16));
  ASSERT_EQ(in.geometry.size(), static_cast<size_t>(2 * kNumViews * kGeometrySize));
  // The union box spans columns/rows 2..13 (12 px), sampled at 16 px: red (x's mask, channel 3)
  // fills the top left, blue (y's mask, channel 4) the bottom right; never both.
  const size_t plane = 16 * 16;
  auto at = [&](int view, int ch, int x, int y) {
    return in.crops[(view * kVerifierChannels + ch) * plane + y * 16 + x];
  };
  EXPECT_EQ(at(0, 3, 1, 1), 255);
  EXPECT_EQ(at(0, 4, 1, 1), 0);
  EXPECT_EQ(at(0, 0, 1, 1), 200);  // red inside x's mask
  EXPECT_EQ(at(0, 4, 14, 14), 255);
  EXPECT_EQ(at(0, 2, 14, 14), 200);
  EXPECT_EQ(at(1, 3, 8, 1), 0);  // between the blocks: background
  EXPECT_EQ(at(1, 0, 8, 1), 0);
  // Depth relative to the pair's mean (2.05 m) in 2 mm steps: red 25 steps nearer, blue farther.
  EXPECT_EQ(at(0, 5, 1, 1), 128 - 25);
  EXPECT_EQ(at(0, 5, 14, 14), 128 + 25);
  EXPECT_EQ(at(0, 5, 8, 1), 0);
  // Feasible relations are the LTP's for the pair: the four object-object ones.
  EXPECT_EQ(in.num_feasible(), 4);
  EXPECT_TRUE(in.feasible[relations::Code("on")]);
  EXPECT_FLOAT_EQ(in.gripper_width_m, 0.05f);
  // Geometry: the subject's tokens first.
  EXPECT_EQ(in.geometry[0], tokens.geometry[red * kNumViews * kGeometrySize]);
  // An image to show an endpoint: the RGB crop and the mask overlay.
  EXPECT_EQ(VerifierRgb(in, 0).size(), 3 * plane);
  EXPECT_EQ(VerifierMaskOverlay(in, 0)[(1 * 16 + 1) * 3 + 0], 255);
  EXPECT_THROW(BuildVerifierInput(tokens, red, red, views, instances, cfg), std::invalid_argument);
  EXPECT_THROW(BuildVerifierInput(tokens, red, 7, views, instances, cfg), std::invalid_argument);
  EXPECT_EQ(VerifierInputShape(cfg).at(2), 16);
}

}  // namespace
}  // namespace tts::relation
