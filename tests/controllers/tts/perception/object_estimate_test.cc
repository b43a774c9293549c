// Object estimates from masks and depth: a top seen from above gives its centre, its height and
// the yaw of its sides (a square, modulo 90 degrees) or of its long axis (a bar).

#include "controllers/tts/perception/object_estimate.h"

#include <cmath>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "common/vision/camera_model.h"

namespace tts::perception {
namespace {

// A 128 px camera 0.46 m above a flat top at z = 0.04 (looking straight down), the top a
// rectangle of `length` x `width` centred at `centre`, turned by `yaw`.
struct Scene {
  std::vector<robots::CameraFrame> views;
  std::vector<std::vector<InstanceView>> instances;
};

Scene Top(const Eigen::Vector2d& centre, double length, double width, double yaw) {
  robots::CameraFrame f;
  f.name = "eye_in_hand";
  const int N = 128;
  f.K = {N, N, 300.0, 300.0, N / 2.0, N / 2.0};
  f.world_T_cam = Eigen::Isometry3d::Identity();
  f.world_T_cam.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  f.world_T_cam.translation() = Eigen::Vector3d(0, 0, 0.5);
  f.depth_m = robots::DepthImage(N, N);
  InstanceView inst;
  inst.label = "block";
  inst.mask = Mask(N, N);
  inst.u0 = N;
  inst.v0 = N;
  const Eigen::Rotation2Dd turn(-yaw);
  for (int v = 0; v < N; ++v)
    for (int u = 0; u < N; ++u) {
      const double d = 0.46;
      const Eigen::Vector3d p = vision::Unproject(f.K, f.world_T_cam, Eigen::Vector2d(u + 0.5, v + 0.5), d);
      const Eigen::Vector2d local = turn * (p.head<2>() - centre);
      f.depth_m.at(u, v) = static_cast<float>(d);
      if (std::abs(local.x()) > length / 2 || std::abs(local.y()) > width / 2) continue;
      inst.mask.at(u, v) = 1;
      ++inst.pixels;
      inst.u0 = std::min(inst.u0, u);
      inst.v0 = std::min(inst.v0, v);
      inst.u1 = std::max(inst.u1, u + 1);
      inst.v1 = std::max(inst.v1, v + 1);
    }
  Scene s;
  s.views = {f};
  s.instances = {{inst}};
  return s;
}

TEST(ObjectEstimate, ASquareTopGivesItsCentreHeightAndSideYaw) {
  const Scene s = Top({0.01, -0.02}, 0.04, 0.04, 20 * M_PI / 180);
  const ObjectEstimate e = EstimateObject(s.views, s.instances, "block");
  ASSERT_TRUE(e.seen);
  EXPECT_NEAR(e.top_centre.x(), 0.01, 0.002);
  EXPECT_NEAR(e.top_centre.y(), -0.02, 0.002);
  EXPECT_NEAR(e.top_centre.z(), 0.04, 0.001);
  EXPECT_NEAR(e.yaw4_rad, 20 * M_PI / 180, 4 * M_PI / 180);  // 1-degree turns, 26 px sides
  EXPECT_GT(e.strength4, 0.05);
  EXPECT_LT(e.strength2, 0.1);  // a square has no long axis
  // Turned by 70 degrees it is the same square: -20 degrees modulo 90.
  const Scene s70 = Top({0.01, -0.02}, 0.04, 0.04, 70 * M_PI / 180);
  EXPECT_NEAR(EstimateObject(s70.views, s70.instances, "block").yaw4_rad, -20 * M_PI / 180, 4 * M_PI / 180);
}

TEST(ObjectEstimate, ABarGivesItsLongAxis) {
  const Scene s = Top({0.0, 0.0}, 0.08, 0.02, -30 * M_PI / 180);
  const ObjectEstimate e = EstimateObject(s.views, s.instances, "block");
  ASSERT_TRUE(e.seen);
  EXPECT_NEAR(e.yaw2_rad, -30 * M_PI / 180, 3 * M_PI / 180);
  EXPECT_GT(e.strength2, 0.5);
  EXPECT_NEAR(e.half_long_m, 0.04, 0.004);  // the 2nd to 98th percentile
  EXPECT_NEAR(e.half_short_m, 0.01, 0.003);
}

TEST(ObjectEstimate, UnseenAndMissingDepthGiveNothing) {
  const Scene s = Top({0.0, 0.0}, 0.04, 0.04, 0.0);
  EXPECT_FALSE(EstimateObject(s.views, s.instances, "other").seen);
  Scene no_depth = s;
  no_depth.views[0].depth_m = robots::DepthImage();
  EXPECT_FALSE(EstimateObject(no_depth.views, no_depth.instances, "block").seen);
}

}  // namespace
}  // namespace tts::perception
