#pragma once
// Collision queries against a world's current scene, apart from its dynamics: a collision world
// of its own holding the table and every present object of the World at its pose as of the
// last Sync(), and the links of an arm (any RobotDescription: the world's robot or a ghost arm)
// that each query poses where it asks. Motion planners check configurations through it (the
// expert's ground truth, harness/episode/sim_ground_truth.h); Bullet stays inside.
//
// Distances: a query hits when the two shapes come closer than the clearance it names (m),
// contacts included. Objects are named by world object index.

#include <memory>
#include <unordered_set>

#include <Eigen/Geometry>

#include "robots/robot_description.h"

namespace tts::world {

class World;

class CollisionChecker {
 public:
  // `world` must outlive the checker; `arm`'s collision shapes are copied.
  CollisionChecker(const World* world, const robots::RobotDescription& arm);
  ~CollisionChecker();
  CollisionChecker(const CollisionChecker&) = delete;
  CollisionChecker& operator=(const CollisionChecker&) = delete;

  // Brings the scene to the world's state: objects added, removed or moved since the last call.
  void Sync();

  // Whether the arm's link has collision geometry (the queries below are false for one that
  // has none).
  bool HasGeometry(int link) const;
  // Whether arm link `link` at world_T_link comes closer than clearance_m to the table or to a
  // present object whose index is not in `skip`.
  bool LinkTouchesScene(int link, const Eigen::Isometry3d& world_T_link, double clearance_m,
                        const std::unordered_set<int>& skip);
  // Whether world object `object`, moved to world_T_object for the query only, comes closer
  // than clearance_m to the table or to another present object whose index is not in `skip`.
  bool ObjectTouchesScene(int object, const Eigen::Isometry3d& world_T_object, double clearance_m,
                          const std::unordered_set<int>& skip);
  // Whether arm links a and b at the given poses come closer than clearance_m to each other.
  bool LinksTouch(int a, const Eigen::Isometry3d& world_T_a, int b, const Eigen::Isometry3d& world_T_b,
                  double clearance_m);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tts::world
