#pragma once
// Axis-aligned boxes of objects, in the world or in any frame: what relations are computed
// from (a scene snapshot gives poses and shapes, not contacts).

#include <vector>

#include <Eigen/Geometry>

#include "robots/robot_description.h"
#include "scenarios/scene_state.h"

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
// Box of an object made of one primitive `geometry` centred on its frame or, when `parts` is
// not empty, of those parts (in the object frame), at frame_T_object.
Aabb CompoundAabb(const robots::Geometry& geometry, const std::vector<robots::Shape>& parts,
                  const Eigen::Isometry3d& frame_T_object);
// Box of a whole object (every part of a compound) at its pose in the snapshot, in the frame
// frame_T_world (identity: the world frame).
Aabb ObjectAabb(const ObjectState& object, const Eigen::Isometry3d& frame_T_world = Eigen::Isometry3d::Identity());

// Area (m²) where the xy projections of two boxes overlap.
double FootprintOverlap(const Aabb& a, const Aabb& b);
double FootprintArea(const Aabb& a);

}  // namespace tts::scenarios
