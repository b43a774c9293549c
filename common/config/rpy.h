#pragma once
// The rotation an `rpy` key of the project's files stands for, in URDF's convention: roll,
// pitch, yaw (rad) about the fixed x, y and z axes, applied in that order, so
// R = Rz(yaw) · Ry(pitch) · Rx(roll). One definition for every reader (scenes, camera rigs,
// scenario objects).

#include <Eigen/Geometry>

namespace tts::config {

inline Eigen::Matrix3d RpyRotation(const Eigen::Vector3d& rpy_rad) {
  return (Eigen::AngleAxisd(rpy_rad.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy_rad.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy_rad.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

}  // namespace tts::config
