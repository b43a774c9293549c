#pragma once
// Random, non-overlapping placement of objects on the table or a tray floor: world boxes are
// kept `gap_m` apart in x or y (so fingers fit between neighbours) and inside the area.

#include <optional>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "harness/world/world.h"
#include "robots/robot_description.h"
#include "scenarios/geometry.h"

namespace tts::scenarios {

// A rectangle to place in: the frame's xy plane (z = 0 is the floor objects rest on), size
// centred on the frame origin. The table: a horizontal frame at z = 0; a tray: its floor.
struct PlacementArea {
  Eigen::Isometry3d world_T_area = Eigen::Isometry3d::Identity();
  Eigen::Vector2d size_m = Eigen::Vector2d::Zero();
};

class Placer {
 public:
  explicit Placer(double gap_m = 0.03) : gap_m_(gap_m) {}

  // Something already there (a fixture, a placed object): its world box.
  void Occupy(const Aabb& world_box);
  // A world_T_object for an object made of `shapes` (in the object frame): turned by
  // base_rotation, then by a yaw about the area's z drawn from [yaw_min, yaw_max], at an x, y
  // drawn uniformly so its box lies inside the area, resting on the floor (+ lift_m), clear
  // of everything occupied by gap_m. Up to `tries` draws; occupies the result; nullopt if
  // nothing fits.
  std::optional<Eigen::Isometry3d> Place(const PlacementArea& area, const std::vector<robots::Shape>& shapes,
                                         const Eigen::Matrix3d& base_rotation, double yaw_min_rad, double yaw_max_rad,
                                         std::mt19937_64* rng, double lift_m = 0.0, int tries = 500);
  // The same at a given spot of the area: the object's box centred (in x, y) at area_xy_m,
  // turned by yaw_rad, resting on the floor (+ lift_m); nullopt (nothing occupied) unless it
  // is inside the area and clear.
  std::optional<Eigen::Isometry3d> PlaceAt(const PlacementArea& area, const std::vector<robots::Shape>& shapes,
                                           const Eigen::Matrix3d& base_rotation, const Eigen::Vector2d& area_xy_m,
                                           double yaw_rad, double lift_m = 0.0);
  const std::vector<Aabb>& occupied() const { return occupied_; }

 private:
  double gap_m_;
  std::vector<Aabb> occupied_;
};

// The shapes of an object spec (its parts, or its one geometry at the object frame).
std::vector<robots::Shape> SpecShapes(const world::ObjectSpec& spec);
// Box of an object spec at spec.pose (before it is in a world).
Aabb SpecAabb(const world::ObjectSpec& spec);

}  // namespace tts::scenarios
