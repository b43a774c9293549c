#include "common/vision/point_seeds.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tts::vision {
namespace {

constexpr int kW = 128, kH = 128;

Mask Rect(int u0, int v0, int w, int h) {
  Mask m(kW, kH);
  for (int v = v0; v < v0 + h; ++v)
    for (int u = u0; u < u0 + w; ++u) m.at(u, v) = 1;
  return m;
}

Mask Disc(double cu, double cv, double r) {
  Mask m(kW, kH);
  for (int v = 0; v < kH; ++v)
    for (int u = 0; u < kW; ++u) m.at(u, v) = std::hypot(u + 0.5 - cu, v + 0.5 - cv) <= r ? 1 : 0;
  return m;
}

// Every pixel within `margin` (chessboard) of the seed's pixel is in the mask.
bool InsideWithMargin(const Mask& m, const SeedPoint& s, int margin) {
  const int u = static_cast<int>(std::floor(s.u)), v = static_cast<int>(std::floor(s.v));
  for (int dv = -margin; dv <= margin; ++dv)
    for (int du = -margin; du <= margin; ++du) {
      const int a = u + du, b = v + dv;
      if (a < 0 || a >= m.width || b < 0 || b >= m.height || m.at(a, b) == 0) return false;
    }
  return true;
}

TEST(PointSeeds, InsideTheMasksAwayFromTheBorderLabelledAndAtMostPerInstance) {
  const Mask x = Rect(20, 30, 20, 20), y = Disc(90, 80, 12);
  const std::vector<SeedPoint> seeds = SeedPoints(x, y, 16);
  ASSERT_EQ(seeds.size(), 32u);
  for (size_t i = 0; i < seeds.size(); ++i) {
    const SeedPoint& s = seeds[i];
    EXPECT_EQ(s.instance, i < 16 ? 0 : 1);  // x's first
    EXPECT_TRUE(InsideWithMargin(s.instance == 0 ? x : y, s, 2)) << i << ": " << s.u << ", " << s.v;
    EXPECT_FLOAT_EQ(s.u - std::floor(s.u), 0.5f);  // pixel centres
    EXPECT_FLOAT_EQ(s.v - std::floor(s.v), 0.5f);
  }
}

TEST(PointSeeds, SpreadEvenlyOverTheMask) {
  // 20 x 20 square: pixels more than 2 px inside its border form a 16 x 16 core (pixels 22..37
  // across); the largest grid step with 16 hits is 5: a 4 x 4 grid from the core's first pixel
  // to its last, spanning 15 px each way.
  const std::vector<SeedPoint> seeds = SeedPoints(Rect(20, 30, 20, 20), Mask(), 16);
  ASSERT_EQ(seeds.size(), 16u);
  double min_gap = 1e9, u_lo = 1e9, u_hi = -1e9, v_lo = 1e9, v_hi = -1e9;
  for (size_t i = 0; i < seeds.size(); ++i) {
    u_lo = std::min<double>(u_lo, seeds[i].u), u_hi = std::max<double>(u_hi, seeds[i].u);
    v_lo = std::min<double>(v_lo, seeds[i].v), v_hi = std::max<double>(v_hi, seeds[i].v);
    for (size_t j = 0; j < i; ++j)
      min_gap = std::min<double>(min_gap, std::hypot(seeds[i].u - seeds[j].u, seeds[i].v - seeds[j].v));
  }
  EXPECT_DOUBLE_EQ(min_gap, 5.0);
  EXPECT_DOUBLE_EQ(u_hi - u_lo, 15.0);
  EXPECT_DOUBLE_EQ(v_hi - v_lo, 15.0);
  EXPECT_DOUBLE_EQ(u_lo, 22.5);  // the core starts at pixel 22
  EXPECT_DOUBLE_EQ(v_lo, 32.5);
}

TEST(PointSeeds, Deterministic) {
  const Mask x = Disc(40.3, 50.7, 15), y = Disc(90, 80, 9);
  const std::vector<SeedPoint> a = SeedPoints(x, y, 24), b = SeedPoints(x, y, 24);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].u, b[i].u);
    EXPECT_EQ(a[i].v, b[i].v);
    EXPECT_EQ(a[i].instance, b[i].instance);
  }
}

TEST(PointSeeds, EmptyMaskGivesNoneForItsInstance) {
  const Mask x = Rect(20, 30, 20, 20), empty(kW, kH);
  const std::vector<SeedPoint> only_x = SeedPoints(x, empty, 8);
  ASSERT_EQ(only_x.size(), 8u);
  for (const SeedPoint& s : only_x) EXPECT_EQ(s.instance, 0);
  const std::vector<SeedPoint> only_y = SeedPoints(Mask(), x, 8);  // 0 x 0 mask
  ASSERT_EQ(only_y.size(), 8u);
  for (const SeedPoint& s : only_y) EXPECT_EQ(s.instance, 1);
  EXPECT_TRUE(SeedPoints(empty, empty, 8).empty());
  EXPECT_TRUE(SeedPoints(x, x, 0).empty());
}

TEST(PointSeeds, TinyMasksRelaxTheMarginAndGiveFewerPoints) {
  // One pixel: no margin possible; it is the only seed.
  const std::vector<SeedPoint> one = SeedPoints(Rect(7, 9, 1, 1), Mask(), 5);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_FLOAT_EQ(one[0].u, 7.5f);
  EXPECT_FLOAT_EQ(one[0].v, 9.5f);
  // 3 x 3: only its centre has a 1 px margin, too few for 4 seeds, so all 9 pixels count.
  const std::vector<SeedPoint> four = SeedPoints(Rect(50, 50, 3, 3), Mask(), 4);
  EXPECT_EQ(four.size(), 4u);
  // ... and with 1 seed wanted the margin holds: the centre pixel.
  const std::vector<SeedPoint> centre = SeedPoints(Rect(50, 50, 3, 3), Mask(), 1);
  ASSERT_EQ(centre.size(), 1u);
  EXPECT_FLOAT_EQ(centre[0].u, 51.5f);
  EXPECT_FLOAT_EQ(centre[0].v, 51.5f);
}

TEST(PointSeeds, TheImageEdgeCountsAsMaskBorder) {
  const Mask all = Rect(0, 0, kW, kH);
  for (const SeedPoint& s : SeedPoints(all, Mask(), 64)) {
    EXPECT_GE(s.u, 2.5f);
    EXPECT_LE(s.u, kW - 2.5f);
    EXPECT_GE(s.v, 2.5f);
    EXPECT_LE(s.v, kH - 2.5f);
  }
}

TEST(PointSeeds, RejectsBadArguments) {
  EXPECT_THROW(SeedPoints(Mask(), Mask(), -1), std::invalid_argument);
  EXPECT_THROW(SeedPoints(Mask(), Mask(), 4, -1), std::invalid_argument);
  Mask bad(4, 4);
  bad.data.resize(3);
  EXPECT_THROW(SeedPoints(bad, Mask(), 4), std::invalid_argument);
}

}  // namespace
}  // namespace tts::vision
