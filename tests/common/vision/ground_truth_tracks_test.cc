#include "common/vision/ground_truth_tracks.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace tts::vision {
namespace {

constexpr double kPi = 3.14159265358979323846;

// fx = fy = 100 px, principal point (63.5, 63.5) so that offsets of whole centimetres at 1 m
// land on pixel centres (pixel i spans [i, i + 1)).
robots::Intrinsics K128() {
  robots::Intrinsics K;
  K.width = K.height = 128;
  K.fx = K.fy = 100;
  K.cx = K.cy = 63.5;
  return K;
}

// A camera 2 m above the world origin's (0.2, 0) looking straight down: camera x = world x,
// camera y = -world y, camera z = -world z, so a world point (x, y, z) is at camera
// (x - 0.2, -y, 2 - z).
Eigen::Isometry3d TopDownCamera() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Vector3d(1, -1, -1).asDiagonal();
  T.translation() = Eigen::Vector3d(0.2, 0, 2);
  return T;
}

Eigen::Isometry3d Pose(const Eigen::Vector3d& t, const Eigen::AngleAxisd& r = Eigen::AngleAxisd::Identity()) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = r.toRotationMatrix();
  T.translation() = t;
  return T;
}

robots::DepthImage Flat(float z_m) {
  robots::DepthImage d(128, 128);
  for (float& z : d.data) z = z_m;
  return d;
}

GtFrame Frame(const robots::DepthImage& depth, const Eigen::Isometry3d& world_T_x, const Eigen::Isometry3d& world_T_y) {
  return GtFrame{&depth, K128(), TopDownCamera(), world_T_x, world_T_y};
}

TEST(GroundTruthTracks, ProjectsObjectFixedPointsAsComputedByHand) {
  // Seed a on x at (73.5, 63.5): 10 px right of the principal point; frame 0's depth 1 m gives
  // camera (0.1, 0, 1) = world (0.3, 0, 1). x sits at world (0.2, 0, 1): a = (0.1, 0, 0) in x.
  // Seed b on y at (53.5, 73.5): camera (-0.1, 0.1, 1) = world (0.1, -0.1, 1); y sits at
  // (0, -0.1, 1): b = (0.1, 0, 0) in y. Seed c at (10.5, 10.5) has no depth.
  const std::vector<SeedPoint> seeds = {{73.5f, 63.5f, 0}, {53.5f, 73.5f, 1}, {10.5f, 10.5f, 0}};
  const Eigen::Isometry3d y_pose = Pose({0, -0.1, 1});

  robots::DepthImage d0 = Flat(1.0f);
  d0.at(10, 10) = 0;
  // Frame 1: x moves by (0.05, 0.02, 0) and turns 90 deg about its z: a = (0.25, 0.02, 1) +
  // (0, 0.1, 0) = world (0.25, 0.12, 1) = camera (0.05, -0.12, 1) -> (63.5 + 5, 63.5 - 12) =
  // (68.5, 51.5), depth 1 m agrees. An occluder at 0.6 m hides b's pixel (53, 73).
  robots::DepthImage d1 = Flat(1.0f);
  d1.at(53, 73) = 0.6f;
  // Frame 2: x back at (0.2, 0, 1) turned 90 deg about its y: a -> (0, 0, -0.1) in the world's
  // axes, world (0.2, 0, 0.9) = camera (0, 0, 1.1) -> (63.5, 63.5) at z = 1.1 m, where the
  // depth says 1.1 m. b unoccluded again.
  robots::DepthImage d2 = Flat(1.0f);
  d2.at(63, 63) = 1.1f;
  // Frame 3: x at (1.2, 0, 1): a = world (1.3, 0, 1) = camera (1.1, 0, 1) -> u = 63.5 + 110 =
  // 173.5, outside the 128 px image.
  const robots::DepthImage d3 = Flat(1.0f);
  // Frame 4: x at (0.2, 0, 2.5): a = camera z 2 - 2.5 < 0, behind the camera.
  const std::vector<GtFrame> frames = {
      Frame(d0, Pose({0.2, 0, 1}), y_pose),
      Frame(d1, Pose({0.25, 0.02, 1}, Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitZ())), y_pose),
      Frame(d2, Pose({0.2, 0, 1}, Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitY())), y_pose),
      Frame(d3, Pose({1.2, 0, 1}), y_pose),
      Frame(d3, Pose({0.2, 0, 2.5}), y_pose),
  };
  const Tracks t = GroundTruthTracks(seeds, frames);
  ASSERT_EQ(t.frames, 5);
  ASSERT_EQ(t.points, 3);
  EXPECT_EQ(t.instance, (std::vector<int8_t>{0, 1, 0}));
  constexpr double kTol = 1e-3;

  // a
  EXPECT_NEAR(t.u(0, 0), 73.5, kTol);
  EXPECT_NEAR(t.v(0, 0), 63.5, kTol);
  EXPECT_TRUE(t.Flag(0, 0));
  EXPECT_NEAR(t.u(1, 0), 68.5, kTol);
  EXPECT_NEAR(t.v(1, 0), 51.5, kTol);
  EXPECT_TRUE(t.Flag(1, 0));
  EXPECT_NEAR(t.u(2, 0), 63.5, kTol);
  EXPECT_NEAR(t.v(2, 0), 63.5, kTol);
  EXPECT_TRUE(t.Flag(2, 0));
  EXPECT_NEAR(t.u(3, 0), 173.5, kTol);
  EXPECT_NEAR(t.v(3, 0), 63.5, kTol);
  EXPECT_FALSE(t.Flag(3, 0));           // left the image
  EXPECT_NEAR(t.u(4, 0), 173.5, kTol);  // behind the camera: the previous uv
  EXPECT_FALSE(t.Flag(4, 0));

  // b: y never moves.
  for (int f = 0; f < 5; ++f) {
    EXPECT_NEAR(t.u(f, 1), 53.5, kTol);
    EXPECT_NEAR(t.v(f, 1), 73.5, kTol);
    EXPECT_EQ(t.Flag(f, 1), f != 1) << "frame " << f;  // occluded in frame 1 only
  }

  // c: no depth at its seed, so never anchored: invisible throughout, uv = the seed.
  for (int f = 0; f < 5; ++f) {
    EXPECT_FALSE(t.Flag(f, 2));
    EXPECT_FLOAT_EQ(t.u(f, 2), 10.5f);
    EXPECT_FLOAT_EQ(t.v(f, 2), 10.5f);
  }
}

TEST(GroundTruthTracks, VisibilityFollowsTheDepthTolerance) {
  // One point on x at camera (0, 0, 1) that stays put; only frame 1's depth at its pixel
  // changes. Tolerance max(5 mm, 2 % of 1 m) = 20 mm.
  const std::vector<SeedPoint> seeds = {{63.5f, 63.5f, 0}};
  const robots::DepthImage d0 = Flat(1.0f);
  const auto visible_with_depth = [&](float z) {
    robots::DepthImage d1 = Flat(1.0f);
    d1.at(63, 63) = z;
    const Eigen::Isometry3d x = Pose({0.2, 0, 1});
    return GroundTruthTracks(seeds, {Frame(d0, x, x), Frame(d1, x, x)}).Flag(1, 0);
  };
  EXPECT_TRUE(visible_with_depth(1.0f));
  EXPECT_TRUE(visible_with_depth(0.985f));
  EXPECT_TRUE(visible_with_depth(1.015f));
  EXPECT_FALSE(visible_with_depth(0.97f));  // an occluder 3 cm nearer
  EXPECT_FALSE(visible_with_depth(1.05f));  // the surface is elsewhere
  EXPECT_FALSE(visible_with_depth(0.0f));   // no hit

  GtTrackOptions strict;
  strict.depth_tolerance_m = 0.005;
  strict.depth_tolerance_rel = 0.0;
  robots::DepthImage d1 = Flat(1.0f);
  d1.at(63, 63) = 0.99f;
  const Eigen::Isometry3d x = Pose({0.2, 0, 1});
  EXPECT_FALSE(GroundTruthTracks(seeds, {Frame(d0, x, x), Frame(d1, x, x)}, strict).Flag(1, 0));
}

TEST(GroundTruthTracks, SeedsOutsideTheImageAreNeverVisible) {
  const robots::DepthImage d0 = Flat(1.0f);
  const Eigen::Isometry3d x = Pose({0.2, 0, 1});
  const Tracks t = GroundTruthTracks({{-3.0f, 20.0f, 1}, {128.0f, 5.0f, 0}}, {Frame(d0, x, x), Frame(d0, x, x)});
  for (int f = 0; f < 2; ++f)
    for (int p = 0; p < 2; ++p) EXPECT_FALSE(t.Flag(f, p));
}

TEST(GroundTruthTracks, NoFramesGiveEmptyTracksAndBadInputThrows) {
  const Tracks none = GroundTruthTracks({{1.5f, 1.5f, 0}}, {});
  EXPECT_EQ(none.frames, 0);
  EXPECT_EQ(none.points, 1);

  const robots::DepthImage d0 = Flat(1.0f);
  const Eigen::Isometry3d x = Pose({0.2, 0, 1});
  GtFrame no_depth = Frame(d0, x, x);
  no_depth.depth = nullptr;
  EXPECT_THROW(GroundTruthTracks({}, {no_depth}), std::invalid_argument);
  const robots::DepthImage small(64, 64);
  EXPECT_THROW(GroundTruthTracks({}, {Frame(small, x, x)}), std::invalid_argument);
  EXPECT_THROW(GroundTruthTracks({{1.5f, 1.5f, 2}}, {Frame(d0, x, x)}), std::invalid_argument);
}

}  // namespace
}  // namespace tts::vision
