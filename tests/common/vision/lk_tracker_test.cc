#include "common/vision/lk_tracker.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "tests/common/vision/blob_texture.h"

namespace tts::vision {
namespace {

constexpr int kSize = BlobTexture::kSize;

std::vector<SeedPoint> Grid(int lo, int hi, int step) {
  std::vector<SeedPoint> seeds;
  for (int v = lo; v <= hi; v += step)
    for (int u = lo; u <= hi; u += step) seeds.push_back({u + 0.5f, v + 0.5f, (u + v) % 2});
  return seeds;
}

std::vector<const robots::RgbImage*> Pointers(const std::vector<robots::RgbImage>& images) {
  std::vector<const robots::RgbImage*> p;
  for (const robots::RgbImage& i : images) p.push_back(&i);
  return p;
}

TEST(LkTracker, RecoversASubPixelTranslation) {
  const BlobTexture texture(7);
  const double du = 0.7, dv = -0.4;  // px per frame
  constexpr int kFrames = 8;
  std::vector<robots::RgbImage> images;
  for (int t = 0; t < kFrames; ++t) images.push_back(texture.Render(du * t, dv * t));
  const std::vector<SeedPoint> seeds = Grid(24, 100, 8);
  const Tracks tracks = TrackLucasKanade(Pointers(images), seeds);
  ASSERT_EQ(tracks.frames, kFrames);
  ASSERT_EQ(tracks.points, static_cast<int>(seeds.size()));
  double worst = 0;
  for (int p = 0; p < tracks.points; ++p) {
    EXPECT_EQ(tracks.instance[p], seeds[p].instance);
    for (int t = 0; t < kFrames; ++t) {
      ASSERT_TRUE(tracks.Flag(t, p)) << "point " << p << " lost at frame " << t;
      const double err = std::hypot(tracks.u(t, p) - (seeds[p].u + du * t), tracks.v(t, p) - (seeds[p].v + dv * t));
      worst = std::max(worst, err);
    }
  }
  EXPECT_LT(worst, 0.2);
}

TEST(LkTracker, RecoversLargerMotionThroughThePyramid) {
  const BlobTexture texture(11);
  const double du = -3.0, dv = 2.5;
  std::vector<robots::RgbImage> images;
  for (int t = 0; t < 5; ++t) images.push_back(texture.Render(du * t, dv * t));
  const std::vector<SeedPoint> seeds = Grid(40, 88, 8);
  const Tracks tracks = TrackLucasKanade(Pointers(images), seeds);
  for (int p = 0; p < tracks.points; ++p) {
    ASSERT_TRUE(tracks.Flag(4, p)) << "point " << p;
    EXPECT_NEAR(tracks.u(4, p), seeds[p].u + 4 * du, 0.2);
    EXPECT_NEAR(tracks.v(4, p), seeds[p].v + 4 * dv, 0.2);
  }
}

TEST(LkTracker, PointsWhoseTextureVanishesAreLostForGood) {
  const BlobTexture texture(7);
  const double du = 0.6, dv = 0.3;
  constexpr int kFrames = 7, kFlatFrame = 3;
  std::vector<robots::RgbImage> images;
  for (int t = 0; t < kFrames; ++t) images.push_back(texture.Render(du * t, dv * t));
  // Frame 3 only: the left half of the image becomes flat grey; frames 4.. are textured again.
  for (int j = 0; j < kSize; ++j)
    for (int i = 0; i < kSize / 2; ++i)
      for (int c = 0; c < 3; ++c) images[kFlatFrame].at(i, j, c) = 90;
  const std::vector<SeedPoint> seeds = {{30.5f, 60.5f, 0}, {40.5f, 40.5f, 0}, {90.5f, 60.5f, 1}, {100.5f, 80.5f, 1}};
  const Tracks tracks = TrackLucasKanade(Pointers(images), seeds);
  for (int p = 0; p < 2; ++p) {  // in the flat half
    for (int t = 0; t < kFlatFrame; ++t) EXPECT_TRUE(tracks.Flag(t, p)) << p << " at " << t;
    for (int t = kFlatFrame; t < kFrames; ++t) {
      EXPECT_FALSE(tracks.Flag(t, p)) << p << " at " << t;
      // The last good position is kept.
      EXPECT_EQ(tracks.u(t, p), tracks.u(kFlatFrame - 1, p));
      EXPECT_EQ(tracks.v(t, p), tracks.v(kFlatFrame - 1, p));
    }
    EXPECT_NEAR(tracks.u(kFlatFrame - 1, p), seeds[p].u + du * (kFlatFrame - 1), 0.2);
  }
  for (int p = 2; p < 4; ++p) {  // in the textured half, far from the flat one
    for (int t = 0; t < kFrames; ++t) ASSERT_TRUE(tracks.Flag(t, p)) << p << " at " << t;
    EXPECT_NEAR(tracks.u(kFrames - 1, p), seeds[p].u + du * (kFrames - 1), 0.2);
    EXPECT_NEAR(tracks.v(kFrames - 1, p), seeds[p].v + dv * (kFrames - 1), 0.2);
  }
}

TEST(LkTracker, ChangedContentFailsTheForwardBackwardCheck) {
  // From frame 2 on, a different texture: nothing of frame 1 can be found in it consistently.
  const BlobTexture a(7), b(12345);
  std::vector<robots::RgbImage> images = {a.Render(0, 0), a.Render(0.5, 0), b.Render(0, 0), b.Render(0.5, 0)};
  const std::vector<SeedPoint> seeds = Grid(24, 100, 8);
  const Tracks tracks = TrackLucasKanade(Pointers(images), seeds);
  int survived = 0;
  for (int p = 0; p < tracks.points; ++p) {
    EXPECT_TRUE(tracks.Flag(1, p));
    survived += tracks.Flag(3, p);
  }
  // A rare point may find a chance match; almost all must be lost.
  EXPECT_LE(survived, tracks.points / 10) << survived << " of " << tracks.points;

  // The optional appearance check drops the chance matches too, and keeps the real track.
  LkOptions appearance;
  appearance.max_patch_error = 8;
  const Tracks checked = TrackLucasKanade(Pointers(images), seeds, appearance);
  for (int p = 0; p < checked.points; ++p) {
    EXPECT_TRUE(checked.Flag(1, p)) << p;
    EXPECT_FALSE(checked.Flag(3, p)) << p;
  }
}

TEST(LkTracker, PointsLeavingTheImageAreLost) {
  const BlobTexture texture(7);
  const double du = 3.0;
  std::vector<robots::RgbImage> images;
  for (int t = 0; t < 6; ++t) images.push_back(texture.Render(du * t, 0));
  // 120.5 -> 123.5 -> 126.5 -> 129.5 (outside from frame 3).
  const std::vector<SeedPoint> seeds = {{120.5f, 64.5f, 0}, {-1.0f, 64.5f, 1}, {60.5f, 64.5f, 0}};
  const Tracks tracks = TrackLucasKanade(Pointers(images), seeds);
  for (int t = 3; t < 6; ++t) {
    EXPECT_FALSE(tracks.Flag(t, 0)) << t;
    EXPECT_LT(tracks.u(t, 0), kSize);  // the last position inside the image
  }
  for (int t = 0; t < 6; ++t) EXPECT_FALSE(tracks.Flag(t, 1)) << t;  // seeded outside
  for (int t = 0; t < 6; ++t) EXPECT_TRUE(tracks.Flag(t, 2)) << t;
  EXPECT_NEAR(tracks.u(5, 2), 60.5 + 5 * du, 0.2);
}

TEST(LkTracker, EmptyInputsAndBadArguments) {
  EXPECT_EQ(TrackLucasKanade({}, {{1.5f, 1.5f, 0}}).frames, 0);
  const robots::RgbImage img = BlobTexture(1).Render(0, 0);
  const Tracks one = TrackLucasKanade({&img}, {{1.5f, 1.5f, 1}});
  EXPECT_EQ(one.frames, 1);
  EXPECT_TRUE(one.Flag(0, 0));
  EXPECT_EQ(one.instance[0], 1);
  EXPECT_EQ(TrackLucasKanade({&img, &img}, {}).points, 0);

  const robots::RgbImage small(64, 64);
  EXPECT_THROW(TrackLucasKanade({&img, &small}, {}), std::invalid_argument);
  EXPECT_THROW(TrackLucasKanade({&img, nullptr}, {}), std::invalid_argument);
  LkOptions even;
  even.window_px = 10;
  EXPECT_THROW(TrackLucasKanade({&img}, {}, even), std::invalid_argument);
  LkOptions no_fb;
  no_fb.fb_threshold_px = 0;
  EXPECT_THROW(TrackLucasKanade({&img}, {}, no_fb), std::invalid_argument);
  LkOptions negative_patch_error;
  negative_patch_error.max_patch_error = -1;
  EXPECT_THROW(TrackLucasKanade({&img}, {}, negative_patch_error), std::invalid_argument);
}

}  // namespace
}  // namespace tts::vision
