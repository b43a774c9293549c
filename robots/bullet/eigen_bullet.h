#pragma once
// Conversions between Eigen and Bullet types. Include only from files that use Bullet.

#include <LinearMath/btTransform.h>
#include <Eigen/Geometry>

namespace tts::robots {

inline btVector3 ToBt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
inline Eigen::Vector3d ToEigen(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }

inline btQuaternion ToBt(const Eigen::Quaterniond& q) { return btQuaternion(q.x(), q.y(), q.z(), q.w()); }
inline Eigen::Quaterniond ToEigen(const btQuaternion& q) { return Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()); }

inline btTransform ToBt(const Eigen::Isometry3d& t) {
  return btTransform(ToBt(Eigen::Quaterniond(t.linear()).normalized()), ToBt(Eigen::Vector3d(t.translation())));
}
inline Eigen::Isometry3d ToEigen(const btTransform& t) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = ToEigen(t.getRotation()).normalized().toRotationMatrix();
  out.translation() = ToEigen(t.getOrigin());
  return out;
}

}  // namespace tts::robots
