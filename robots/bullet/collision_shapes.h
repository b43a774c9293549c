#pragma once
// Bullet collision shapes from robots::Geometry. Shapes are owned by the returned unique_ptr;
// compounds own their children through ShapeStore.

#include <memory>
#include <vector>

#include <BulletCollision/CollisionShapes/btCollisionShape.h>

#include "robots/robot_description.h"

class btCompoundShape;

namespace tts::robots {

// Owns every Bullet shape made for one body (Bullet's shapes do not own their children).
class ShapeStore {
 public:
  btCollisionShape* Make(const Geometry& geometry);  // throws std::invalid_argument for meshes
  // A compound of `shapes` placed at frame_T_link · link_T_shape.
  btCompoundShape* MakeCompound(const std::vector<Shape>& shapes, const Eigen::Isometry3d& frame_T_link);

 private:
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
};

}  // namespace tts::robots
