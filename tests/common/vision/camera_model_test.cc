#include "common/vision/camera_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace tts::vision {
namespace {

robots::Intrinsics MakeK() {
  robots::Intrinsics K;
  K.width = 320;
  K.height = 200;
  K.fx = 250.0;
  K.fy = 270.0;
  K.cx = 97.3;  // deliberately far from the centre
  K.cy = 131.8;
  return K;
}

TEST(CameraModel, ClipMatrixMapsToPixelCoordinatesAndDepthRange) {
  const robots::Intrinsics K = MakeK();
  const double near_m = 0.05, far_m = 8.0;
  const Eigen::Matrix4d P = ClipFromCamera(K, near_m, far_m);
  for (const Eigen::Vector3d& p :
       {Eigen::Vector3d(0.1, -0.2, 0.7), Eigen::Vector3d(-1.0, 0.4, 3.0), Eigen::Vector3d(0.0, 0.0, 1.0)}) {
    const Eigen::Vector4d clip = P * p.homogeneous();
    const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
    // OpenGL viewport transform of a K.width x K.height viewport at the origin.
    const Eigen::Vector2d window((ndc.x() + 1) / 2 * K.width, (ndc.y() + 1) / 2 * K.height);
    const Eigen::Vector2d uv = ProjectFromCamera(K, p);
    EXPECT_NEAR(window.x(), uv.x(), 1e-9);
    EXPECT_NEAR(window.y(), uv.y(), 1e-9);
    EXPECT_NEAR(uv.x(), K.fx * p.x() / p.z() + K.cx, 1e-12);
  }
  const auto ndc_z = [&](double z) {
    const Eigen::Vector4d clip = P * Eigen::Vector4d(0, 0, z, 1);
    return clip.z() / clip.w();
  };
  EXPECT_NEAR(ndc_z(near_m), -1.0, 1e-12);
  EXPECT_NEAR(ndc_z(far_m), 1.0, 1e-12);
  EXPECT_LT(ndc_z(1.0), ndc_z(2.0));
}

TEST(CameraModel, RejectsBadClipPlanesAndIntrinsics) {
  robots::Intrinsics K = MakeK();
  EXPECT_THROW(ClipFromCamera(K, 1.0, 0.5), std::invalid_argument);
  EXPECT_THROW(ClipFromCamera(K, 0.0, 1.0), std::invalid_argument);
  K.fx = 0;
  EXPECT_THROW(ClipFromCamera(K, 0.1, 1.0), std::invalid_argument);
}

TEST(CameraModel, ProjectUnprojectRoundTrip) {
  const robots::Intrinsics K = MakeK();
  const Eigen::Isometry3d world_T_cam = LookAt({1.0, -0.5, 1.2}, {0.1, 0.2, 0.0});
  const Eigen::Vector3d p_world(0.3, 0.1, 0.25);
  const Eigen::Vector2d uv = Project(K, world_T_cam, p_world);
  const double z = Depth(world_T_cam, p_world);
  EXPECT_GT(z, 0.0);
  EXPECT_TRUE(Unproject(K, world_T_cam, uv, z).isApprox(p_world, 1e-12));
}

TEST(CameraModel, PixelOfUsesFloorAndRejectsOutside) {
  const robots::Intrinsics K = MakeK();
  EXPECT_EQ(PixelOf(K, {3.999, 0.0}).value(), Eigen::Vector2i(3, 0));
  EXPECT_EQ(PixelOf(K, {4.0, 7.5}).value(), Eigen::Vector2i(4, 7));
  EXPECT_EQ(PixelOf(K, {319.9, 199.9}).value(), Eigen::Vector2i(319, 199));
  EXPECT_FALSE(PixelOf(K, {-0.001, 5.0}).has_value());
  EXPECT_FALSE(PixelOf(K, {320.0, 5.0}).has_value());
  EXPECT_FALSE(PixelOf(K, {5.0, 200.0}).has_value());
}

TEST(CameraModel, LookAtPointsTheOpticalAxisAndKeepsUpUp) {
  const robots::Intrinsics K = MakeK();
  const Eigen::Vector3d eye(2.0, 1.0, 1.5), target(0.0, 0.0, 0.5);
  const Eigen::Isometry3d world_T_cam = LookAt(eye, target);
  EXPECT_TRUE(world_T_cam.linear().isUnitary(1e-12));
  EXPECT_NEAR(world_T_cam.linear().determinant(), 1.0, 1e-12);
  // The target is on the optical axis: it projects to the principal point.
  const Eigen::Vector2d uv = Project(K, world_T_cam, target);
  EXPECT_NEAR(uv.x(), K.cx, 1e-9);
  EXPECT_NEAR(uv.y(), K.cy, 1e-9);
  // A point above the target appears higher in the image (smaller v).
  EXPECT_LT(Project(K, world_T_cam, target + Eigen::Vector3d(0, 0, 0.1)).y(), K.cy);
  EXPECT_THROW(LookAt({0, 0, 2}, {0, 0, 0}), std::invalid_argument);
}

}  // namespace
}  // namespace tts::vision
