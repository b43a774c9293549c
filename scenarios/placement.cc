#include "scenarios/placement.h"

namespace tts::scenarios {
namespace {

Aabb ShapesAabb(const std::vector<robots::Shape>& shapes, const Eigen::Isometry3d& frame_T_object) {
  Aabb box;
  for (const robots::Shape& s : shapes) box.Extend(ShapeAabb(s.geometry, frame_T_object * s.link_T_shape));
  return box;
}

bool Clear(const Aabb& a, const Aabb& b, double gap) {
  constexpr double kZSlack = 1e-3;  // boxes resting on the same floor touch in z only
  const bool x = a.min.x() < b.max.x() + gap && b.min.x() < a.max.x() + gap;
  const bool y = a.min.y() < b.max.y() + gap && b.min.y() < a.max.y() + gap;
  const bool z = a.min.z() < b.max.z() - kZSlack && b.min.z() < a.max.z() - kZSlack;
  return !(x && y && z);
}

}  // namespace

std::optional<Eigen::Isometry3d> Placer::PlaceAt(const PlacementArea& area, const std::vector<robots::Shape>& shapes,
                                                 const Eigen::Matrix3d& base_rotation, const Eigen::Vector2d& area_xy_m,
                                                 double yaw_rad, double lift_m) {
  Eigen::Isometry3d area_T_object = Eigen::Isometry3d::Identity();
  area_T_object.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix() * base_rotation;
  const Aabb local = ShapesAabb(shapes, area_T_object);
  area_T_object.translation() << area_xy_m.x() - local.centre().x(), area_xy_m.y() - local.centre().y(),
      -local.min.z() + lift_m;
  const Aabb in_area = ShapesAabb(shapes, area_T_object);
  constexpr double kEdge = 1e-9;
  if (in_area.min.x() < -area.size_m.x() / 2 - kEdge || in_area.max.x() > area.size_m.x() / 2 + kEdge ||
      in_area.min.y() < -area.size_m.y() / 2 - kEdge || in_area.max.y() > area.size_m.y() / 2 + kEdge)
    return std::nullopt;
  const Eigen::Isometry3d world_T_object = area.world_T_area * area_T_object;
  const Aabb world_box = ShapesAabb(shapes, world_T_object);
  for (const Aabb& o : occupied_)
    if (!Clear(world_box, o, gap_m_)) return std::nullopt;
  occupied_.push_back(world_box);
  return world_T_object;
}

std::vector<robots::Shape> SpecShapes(const world::ObjectSpec& spec) {
  if (!spec.parts.empty()) return spec.parts;
  return {robots::Shape{spec.geometry, Eigen::Isometry3d::Identity(), spec.rgba}};
}

void Placer::Occupy(const Aabb& world_box) { occupied_.push_back(world_box); }

std::optional<Eigen::Isometry3d> Placer::Place(const PlacementArea& area, const std::vector<robots::Shape>& shapes,
                                               const Eigen::Matrix3d& base_rotation, double yaw_min_rad,
                                               double yaw_max_rad, std::mt19937_64* rng, double lift_m, int tries) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int t = 0; t < tries; ++t) {
    const double yaw = yaw_min_rad + (yaw_max_rad - yaw_min_rad) * unit(*rng);
    Eigen::Isometry3d area_T_object = Eigen::Isometry3d::Identity();
    area_T_object.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * base_rotation;
    const Aabb local = ShapesAabb(shapes, area_T_object);
    const double lo_x = -area.size_m.x() / 2 - local.min.x(), hi_x = area.size_m.x() / 2 - local.max.x();
    const double lo_y = -area.size_m.y() / 2 - local.min.y(), hi_y = area.size_m.y() / 2 - local.max.y();
    const double u = unit(*rng), v = unit(*rng);  // drawn even when it cannot fit: a fixed stream
    if (lo_x > hi_x || lo_y > hi_y) continue;
    area_T_object.translation() << lo_x + (hi_x - lo_x) * u, lo_y + (hi_y - lo_y) * v, -local.min.z() + lift_m;
    const Eigen::Isometry3d world_T_object = area.world_T_area * area_T_object;
    const Aabb world_box = ShapesAabb(shapes, world_T_object);
    bool clear = true;
    for (const Aabb& o : occupied_) clear = clear && Clear(world_box, o, gap_m_);
    if (!clear) continue;
    occupied_.push_back(world_box);
    return world_T_object;
  }
  return std::nullopt;
}

Aabb SpecAabb(const world::ObjectSpec& spec) { return CompoundAabb(spec.geometry, spec.parts, spec.pose); }

}  // namespace tts::scenarios
