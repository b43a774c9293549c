#pragma once
// Axis-aligned boxes of objects, in the world or in any frame: what relations are computed
// from (World gives poses and shapes, not contacts).

#include <Eigen/Geometry>

#include "harness/world/world.h"
#include "robots/robot_description.h"

namespace tts::scenarios {

struct Aabb {
  Eigen::Vector3d min = Eigen::Vector3d::Constant(1e300);
  Eigen::Vector3d max = Eigen::Vector3d::Constant(-1e300);
  bool empty() const { return (min.array() > max.array()).any(); }
  Eigen::Vector3d centre() const { return (min + max) / 2; }
  Eigen::Vector3d size() const { return max - min; }
  void Extend(const Aabb& other);
};

// Box of a primitive (box, sphere, cylinder or capsule along its z) at frame_T_shape.
Aabb ShapeAabb(const robots::Geometry& geometry, const Eigen::Isometry3d& frame_T_shape);

// A box part of a compound object: edge lengths `size`, centred at `at` in the object frame.
robots::Shape BoxPart(const Eigen::Vector3d& size, const Eigen::Vector3d& at, const Eigen::Vector4d& rgba);
// Box of a whole object (every part of a compound) at its current pose, in the frame
// frame_T_world (identity: the world frame).
Aabb ObjectAabb(const world::World& world, int object,
                const Eigen::Isometry3d& frame_T_world = Eigen::Isometry3d::Identity());
// Box of an object spec at spec.pose (before it is in a world).
Aabb SpecAabb(const world::ObjectSpec& spec);

// Area (m²) where the xy projections of two boxes overlap.
double FootprintOverlap(const Aabb& a, const Aabb& b);
double FootprintArea(const Aabb& a);

}  // namespace tts::scenarios
