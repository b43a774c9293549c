// The rpy convention of the project's files: URDF's fixed-axis roll, pitch, yaw.

#include "common/config/rpy.h"

#include <cmath>

#include <gtest/gtest.h>

namespace tts::config {
namespace {

TEST(Rpy, EachAngleTurnsAboutItsFixedAxis) {
  EXPECT_TRUE((RpyRotation({0, 0, M_PI / 2}) * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY()));
  EXPECT_TRUE((RpyRotation({0, M_PI / 2, 0}) * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitX()));
  EXPECT_TRUE((RpyRotation({M_PI / 2, 0, 0}) * Eigen::Vector3d::UnitY()).isApprox(Eigen::Vector3d::UnitZ()));
}

TEST(Rpy, RollFirstThenPitchThenYaw) {
  const Eigen::Vector3d rpy(0.3, -0.7, 1.9);
  const Eigen::Matrix3d expected = Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                                   Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()).toRotationMatrix() *
                                   Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()).toRotationMatrix();
  EXPECT_TRUE(RpyRotation(rpy).isApprox(expected, 1e-12));
  // Not the other order.
  const Eigen::Matrix3d reversed = Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()).toRotationMatrix() *
                                   Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()).toRotationMatrix() *
                                   Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_FALSE(RpyRotation(rpy).isApprox(reversed, 1e-3));
}

}  // namespace
}  // namespace tts::config
