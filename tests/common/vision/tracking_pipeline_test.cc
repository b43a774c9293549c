// The whole pipeline on one synthetic segment: seeds from a mask, ground truth from poses and
// depth, Lucas-Kanade from rendered frames, and the error between them — the two kinds of
// tracks must agree point for point and frame for frame. The motion is a zoom plus a drift;
// LK's translation-only model drifts under zoom (~0.02-0.03 px per frame per 1 % of zoom on
// this texture), which bounds how tight the thresholds can be.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "common/vision/ground_truth_tracks.h"
#include "common/vision/lk_tracker.h"
#include "common/vision/point_seeds.h"
#include "common/vision/track_error.h"
#include "tests/common/vision/blob_texture.h"

namespace tts::vision {
namespace {

TEST(TrackingPipeline, LucasKanadeAgreesWithGroundTruthOnAPlaneApproachingTheCamera) {
  constexpr int kSize = BlobTexture::kSize, kFrames = 7;
  robots::Intrinsics K;
  K.width = K.height = kSize;
  K.fx = K.fy = 100;
  K.cx = K.cy = 64;
  // Camera at the world origin (world = camera frame). Object x: a textured plane facing the
  // camera, at depth z_t, drifting sideways by t_t; its texture is painted so that frame 0
  // (z = 1 m, no drift) shows BlobTexture as is. Object y stays put off to the side.
  std::vector<double> z, tx, ty;
  for (int t = 0; t < kFrames; ++t) {
    z.push_back(1.0 - 0.01 * t);  // ~1 % zoom per frame
    tx.push_back(0.005 * t);      // ~0.5 px per frame
    ty.push_back(-0.003 * t);
  }
  const BlobTexture texture(3);
  std::vector<robots::RgbImage> rgb;
  std::vector<robots::DepthImage> depth;
  for (int t = 0; t < kFrames; ++t) {
    // Pixel (u, v) sees plane point X = (u - cx) / fx * z - tx in the object's frame, which
    // frame 0 showed at u0 = fx * X + cx.
    rgb.push_back(texture.RenderMapped([&, t](double u, double v) {
      return Eigen::Vector2d((u - K.cx) * z[t] - K.fx * tx[t] + K.cx, (v - K.cy) * z[t] - K.fy * ty[t] + K.cy);
    }));
    depth.emplace_back(kSize, kSize);
    for (float& d : depth.back().data) d = static_cast<float>(z[t]);
  }

  Mask mask_x(kSize, kSize), mask_y(kSize, kSize);
  for (int v = 34; v < 94; ++v)
    for (int u = 34; u < 94; ++u) mask_x.at(u, v) = 1;
  const std::vector<SeedPoint> seeds = SeedPoints(mask_x, mask_y, 32);
  ASSERT_EQ(seeds.size(), 32u);

  std::vector<GtFrame> gt_frames;
  std::vector<const robots::RgbImage*> frames;
  for (int t = 0; t < kFrames; ++t) {
    GtFrame f;
    f.depth = &depth[t];
    f.K = K;
    f.world_T_x = Eigen::Isometry3d(Eigen::Translation3d(tx[t], ty[t], z[t] - 1.0));
    gt_frames.push_back(f);
    frames.push_back(&rgb[t]);
  }
  const Tracks gt = GroundTruthTracks(seeds, gt_frames);
  const Tracks lk = TrackLucasKanade(frames, seeds);
  const TrackError e = CompareTracks(gt, lk);
  EXPECT_EQ(e.samples, 32 * (kFrames - 1));
  EXPECT_EQ(e.eligible_points, 32);
  EXPECT_EQ(e.lost_points, 0);
  EXPECT_LT(e.median_px, 0.1);  // 0.045 when written
  EXPECT_LT(e.mean_px, 0.15);   // 0.064
  // The points really moved: the outermost ones by several pixels.
  double max_motion = 0;
  for (int p = 0; p < gt.points; ++p)
    max_motion =
        std::max<double>(max_motion, std::hypot(gt.u(kFrames - 1, p) - gt.u(0, p), gt.v(kFrames - 1, p) - gt.v(0, p)));
  EXPECT_GT(max_motion, 4.0);
}

}  // namespace
}  // namespace tts::vision
