#include "robots/bullet/collision_shapes.h"

#include <stdexcept>

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCapsuleShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>

#include "robots/bullet/eigen_bullet.h"

namespace tts::robots {

btCollisionShape* ShapeStore::Make(const Geometry& g) {
  std::unique_ptr<btCollisionShape> shape;
  switch (g.type) {
    case Geometry::Type::kBox:
      shape = std::make_unique<btBoxShape>(ToBt(Eigen::Vector3d(g.box_size_m / 2)));
      break;
    case Geometry::Type::kSphere:
      shape = std::make_unique<btSphereShape>(g.radius_m);
      break;
    case Geometry::Type::kCylinder:
      shape = std::make_unique<btCylinderShapeZ>(btVector3(g.radius_m, g.radius_m, g.length_m / 2));
      break;
    case Geometry::Type::kCapsule:
      shape = std::make_unique<btCapsuleShapeZ>(g.radius_m, g.length_m);
      break;
    case Geometry::Type::kMesh:
      throw std::invalid_argument("mesh collision geometry ('" + g.mesh_file +
                                  "') is not supported; use boxes, spheres, cylinders, capsules");
  }
  // Boxes and cylinders keep their margin inside their true extents; Bullet's default 4 cm
  // would swallow a 4 cm cube. Spheres and capsules are all margin and keep their radius.
  if (g.type == Geometry::Type::kBox || g.type == Geometry::Type::kCylinder) shape->setMargin(0.001);
  shapes_.push_back(std::move(shape));
  return shapes_.back().get();
}

btCompoundShape* ShapeStore::MakeCompound(const std::vector<Shape>& shapes, const Eigen::Isometry3d& frame_T_link) {
  auto compound = std::make_unique<btCompoundShape>(/*enableDynamicAabbTree=*/false);
  for (const Shape& s : shapes) compound->addChildShape(ToBt(frame_T_link * s.link_T_shape), Make(s.geometry));
  btCompoundShape* out = compound.get();
  shapes_.push_back(std::move(compound));
  return out;
}

}  // namespace tts::robots
