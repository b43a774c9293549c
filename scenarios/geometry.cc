#include "scenarios/geometry.h"

#include <algorithm>
#include <cmath>

namespace tts::scenarios {

void Aabb::Extend(const Aabb& other) {
  min = min.cwiseMin(other.min);
  max = max.cwiseMax(other.max);
}

Aabb ShapeAabb(const robots::Geometry& g, const Eigen::Isometry3d& frame_T_shape) {
  const Eigen::Matrix3d R = frame_T_shape.linear();
  const Eigen::Vector3d c = frame_T_shape.translation();
  Eigen::Vector3d half = Eigen::Vector3d::Zero();
  switch (g.type) {
    case robots::Geometry::Type::kBox:
      half = R.cwiseAbs() * (g.box_size_m / 2);
      break;
    case robots::Geometry::Type::kSphere:
      half.setConstant(g.radius_m);
      break;
    case robots::Geometry::Type::kCylinder: {
      // Disc of radius r about the axis a: extent r * sqrt(1 - a_i²) per world axis.
      const Eigen::Vector3d a = R.col(2);
      for (int i = 0; i < 3; ++i)
        half[i] = std::abs(a[i]) * g.length_m / 2 + g.radius_m * std::sqrt(std::max(0.0, 1 - a[i] * a[i]));
      break;
    }
    case robots::Geometry::Type::kCapsule: {
      const Eigen::Vector3d a = R.col(2);
      half = a.cwiseAbs() * (g.length_m / 2) + Eigen::Vector3d::Constant(g.radius_m);
      break;
    }
    case robots::Geometry::Type::kMesh:
      half.setZero();
      break;
  }
  return {c - half, c + half};
}

Aabb CompoundAabb(const robots::Geometry& geometry, const std::vector<robots::Shape>& parts,
                  const Eigen::Isometry3d& frame_T_object) {
  if (parts.empty()) return ShapeAabb(geometry, frame_T_object);
  Aabb box;
  for (const robots::Shape& part : parts) box.Extend(ShapeAabb(part.geometry, frame_T_object * part.link_T_shape));
  return box;
}

Aabb ObjectAabb(const ObjectState& object, const Eigen::Isometry3d& frame_T_world) {
  return CompoundAabb(object.geometry, object.parts, frame_T_world * object.world_T_object);
}

double FootprintOverlap(const Aabb& a, const Aabb& b) {
  const double dx = std::min(a.max.x(), b.max.x()) - std::max(a.min.x(), b.min.x());
  const double dy = std::min(a.max.y(), b.max.y()) - std::max(a.min.y(), b.min.y());
  return dx > 0 && dy > 0 ? dx * dy : 0.0;
}

double FootprintArea(const Aabb& a) {
  return std::max(0.0, a.max.x() - a.min.x()) * std::max(0.0, a.max.y() - a.min.y());
}

robots::Shape BoxPart(const Eigen::Vector3d& size, const Eigen::Vector3d& at, const Eigen::Vector4d& rgba) {
  robots::Shape s;
  s.geometry.type = robots::Geometry::Type::kBox;
  s.geometry.box_size_m = size;
  s.link_T_shape.translation() = at;
  s.rgba = rgba;
  return s;
}

}  // namespace tts::scenarios
