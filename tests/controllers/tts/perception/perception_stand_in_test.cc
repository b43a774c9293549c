#include "controllers/tts/perception/perception_stand_in.h"

#include <gtest/gtest.h>

namespace tts::perception {
namespace {

// A 20x10 view: id 3 fills columns 2..5 of rows 1..4 at depth 1 m; id 7 one pixel at (10, 5).
robots::CameraFrame Frame() {
  robots::CameraFrame f;
  f.name = "third_person";
  f.rgb = robots::RgbImage(20, 10);
  f.depth_m = robots::DepthImage(20, 10);
  f.segmentation = robots::SegmentationImage(20, 10);
  for (int v = 1; v < 5; ++v) {
    for (int u = 2; u < 6; ++u) {
      f.segmentation.at(u, v) = 3;
      f.depth_m.at(u, v) = u == 2 ? 1.2f : 1.0f;
    }
  }
  f.segmentation.at(10, 5) = 7;
  return f;
}

TEST(PerceptionStandIn, InstancesFromMasksWithTheirNouns) {
  PerceptionStandIn p({}, 1);
  const auto out = p.Perceive(Frame(), {{3, "red_block"}, {9, "not_in_view"}});
  ASSERT_EQ(out.size(), 1u);  // id 7 has no noun: not detected; id 9 not in view
  const auto& r = out[0];
  EXPECT_EQ(r.label, "red_block");
  EXPECT_EQ(r.pixels, 16);
  EXPECT_EQ(r.u0, 2);
  EXPECT_EQ(r.v0, 1);
  EXPECT_EQ(r.u1, 6);
  EXPECT_EQ(r.v1, 5);
  EXPECT_NEAR(r.depth_min_m, 1.0, 1e-6);
  EXPECT_NEAR(r.depth_max_m, 1.2, 1e-6);
  EXPECT_NEAR(r.depth_mean_m, 1.05, 1e-6);
  EXPECT_GT(r.depth_std_m, 0.0);
  EXPECT_EQ(r.mask.at(2, 1), 1);
  EXPECT_EQ(r.mask.at(6, 1), 0);
}

TEST(PerceptionStandIn, RefusesFramesWithoutSegmentation) {
  PerceptionStandIn p({}, 1);
  auto f = Frame();
  f.segmentation = {};
  EXPECT_THROW(p.Perceive(f, {{3, "a"}}), std::invalid_argument);
  EXPECT_THROW(PerceptionStandIn({0, 1.5, 0, 1}, 1), std::invalid_argument);
}

TEST(PerceptionStandIn, ErosionAndDilationChangeTheMask) {
  PerceptionOptions grow;
  grow.mask_grow_px = 1;
  PerceptionOptions shrink;
  shrink.mask_grow_px = -1;
  const auto big = PerceptionStandIn(grow, 1).Perceive(Frame(), {{3, "a"}});
  const auto small = PerceptionStandIn(shrink, 1).Perceive(Frame(), {{3, "a"}});
  ASSERT_EQ(big.size(), 1u);
  ASSERT_EQ(small.size(), 1u);
  EXPECT_EQ(big[0].pixels, 36);   // 6x6
  EXPECT_EQ(small[0].pixels, 4);  // 2x2
  // Eroding the single pixel of id 7 removes it.
  EXPECT_TRUE(PerceptionStandIn(shrink, 1).Perceive(Frame(), {{7, "b"}}).empty());
}

TEST(PerceptionStandIn, MissesAndSwapsAreDrawnFromTheSeed) {
  PerceptionOptions o;
  o.miss_probability = 0.5;
  o.swap_probability = 0.5;
  auto run = [&](uint64_t seed) {
    PerceptionStandIn p(o, seed);
    std::string s;
    for (int k = 0; k < 50; ++k) {
      for (const auto& i : p.Perceive(Frame(), {{3, "a"}, {7, "b"}})) s += i.label + std::to_string(i.pixels) + ",";
      s += ";";
    }
    return s;
  };
  EXPECT_EQ(run(5), run(5));
  EXPECT_NE(run(5), run(6));
  const std::string s = run(5);
  EXPECT_NE(s.find("a1,"), std::string::npos);  // a swapped onto the one-pixel instance
  EXPECT_NE(s.find(";;"), std::string::npos);   // a frame with both missed
}

}  // namespace
}  // namespace tts::perception
