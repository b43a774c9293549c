#include "harness/dataset/dataset_types.h"

#include <stdexcept>

namespace tts::dataset {

Eigen::Matrix<double, 7, 1> PoseToVector(const Eigen::Isometry3d& T) {
  Eigen::Quaterniond q(T.rotation());
  q.normalize();
  if (q.w() < 0) q.coeffs() = -q.coeffs();  // one sign per rotation
  Eigen::Matrix<double, 7, 1> v;
  v << T.translation(), q.w(), q.x(), q.y(), q.z();
  return v;
}

Eigen::Isometry3d PoseFromVector(const double* v) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
  T.linear() = Eigen::Quaterniond(v[3], v[4], v[5], v[6]).normalized().toRotationMatrix();
  return T;
}

}  // namespace tts::dataset
