#include "harness/world/collision_checker.h"

#include <stdexcept>
#include <vector>

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btCollisionWorld.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>

#include "harness/world/world.h"
#include "robots/bullet/collision_shapes.h"
#include "robots/bullet/eigen_bullet.h"

namespace tts::world {
namespace {

using robots::ToBt;

constexpr int kTableIndex = -1;

struct HitCallback final : btCollisionWorld::ContactResultCallback {
  bool hit = false;
  double clearance;
  explicit HitCallback(double clearance_m) : clearance(clearance_m) { m_closestDistanceThreshold = clearance_m; }
  btScalar addSingleResult(btManifoldPoint& cp, const btCollisionObjectWrapper*, int, int,
                           const btCollisionObjectWrapper*, int, int) override {
    if (cp.getDistance() < clearance) hit = true;
    return 0;
  }
};

struct Candidates final : btBroadphaseAabbCallback {
  std::vector<btCollisionObject*> objects;
  bool process(const btBroadphaseProxy* proxy) override {
    objects.push_back(static_cast<btCollisionObject*>(proxy->m_clientObject));
    return true;
  }
};

// Whether `object` (posed, not necessarily in `world`) comes closer than `clearance_m` to an
// object of `world` whose user index is not in `skip`. (btCollisionWorld::contactTest queries
// the broadphase with the object's tight box, so it misses boxes a few mm apart; pair tests
// on an enlarged query box do not.)
bool Touches(btCollisionWorld* world, btCollisionObject* object, double clearance_m,
             const std::unordered_set<int>& skip) {
  btVector3 lo, hi;
  object->getCollisionShape()->getAabb(object->getWorldTransform(), lo, hi);
  const btVector3 grow(clearance_m, clearance_m, clearance_m);
  Candidates candidates;
  world->getBroadphase()->aabbTest(lo - grow, hi + grow, candidates);
  for (btCollisionObject* other : candidates.objects) {
    if (other == object || skip.count(other->getUserIndex())) continue;
    HitCallback hit(clearance_m);
    world->contactPairTest(object, other, hit);
    if (hit.hit) return true;
  }
  return false;
}

}  // namespace

struct CollisionChecker::Impl {
  const World* world = nullptr;
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btCollisionWorld collision{&dispatcher, &broadphase, &config};
  robots::ShapeStore shapes;

  std::unique_ptr<btCollisionObject> table;
  std::vector<std::unique_ptr<btCollisionObject>> objects;  // per world object
  std::vector<bool> in_world;
  // One collision object per arm link with collision geometry (link frame = object frame),
  // never added to the collision world: queries pose them.
  std::vector<std::unique_ptr<btCollisionObject>> links;

  ~Impl() {
    for (size_t i = 0; i < objects.size(); ++i)
      if (in_world[i]) collision.removeCollisionObject(objects[i].get());
    if (table) collision.removeCollisionObject(table.get());
  }
};

CollisionChecker::CollisionChecker(const World* world, const robots::RobotDescription& arm)
    : impl_(std::make_unique<Impl>()) {
  if (!world) throw std::invalid_argument("CollisionChecker: world is null");
  Impl& m = *impl_;
  m.world = world;
  m.links.resize(arm.links.size());
  for (size_t l = 0; l < arm.links.size(); ++l) {
    if (arm.links[l].collisions.empty()) continue;
    auto object = std::make_unique<btCollisionObject>();
    object->setCollisionShape(m.shapes.MakeCompound(arm.links[l].collisions, Eigen::Isometry3d::Identity()));
    object->setUserIndex(-100 - static_cast<int>(l));
    m.links[l] = std::move(object);
  }

  const WorldConfig& c = world->config();
  robots::Geometry table;
  table.box_size_m << c.table_size_m, c.table_thickness_m;
  m.table = std::make_unique<btCollisionObject>();
  m.table->setCollisionShape(m.shapes.Make(table));
  Eigen::Isometry3d world_T_table = Eigen::Isometry3d::Identity();
  world_T_table.translation() << c.table_centre_m, -c.table_thickness_m / 2;
  m.table->setWorldTransform(ToBt(world_T_table));
  m.table->setUserIndex(kTableIndex);
  m.collision.addCollisionObject(m.table.get());
}

CollisionChecker::~CollisionChecker() = default;

void CollisionChecker::Sync() {
  Impl& m = *impl_;
  const World& w = *m.world;
  for (int i = static_cast<int>(m.objects.size()); i < w.num_objects(); ++i) {
    const ObjectSpec& spec = w.object_spec(i);
    auto object = std::make_unique<btCollisionObject>();
    std::vector<robots::Shape> parts = spec.parts;
    if (parts.empty()) parts.push_back({spec.geometry, Eigen::Isometry3d::Identity(), spec.rgba});
    object->setCollisionShape(m.shapes.MakeCompound(parts, Eigen::Isometry3d::Identity()));
    object->setUserIndex(i);
    m.objects.push_back(std::move(object));
    m.in_world.push_back(false);
  }
  for (int i = 0; i < w.num_objects(); ++i) {
    const bool present = !w.ObjectRemoved(i);
    if (present && !m.in_world[i]) m.collision.addCollisionObject(m.objects[i].get());
    if (!present && m.in_world[i]) m.collision.removeCollisionObject(m.objects[i].get());
    m.in_world[i] = present;
    if (present) m.objects[i]->setWorldTransform(ToBt(w.ObjectPose(i)));
  }
  m.collision.updateAabbs();
}

bool CollisionChecker::HasGeometry(int link) const { return impl_->links.at(link) != nullptr; }

bool CollisionChecker::LinkTouchesScene(int link, const Eigen::Isometry3d& world_T_link, double clearance_m,
                                        const std::unordered_set<int>& skip) {
  btCollisionObject* object = impl_->links.at(link).get();
  if (!object) return false;
  object->setWorldTransform(ToBt(world_T_link));
  return Touches(&impl_->collision, object, clearance_m, skip);
}

bool CollisionChecker::ObjectTouchesScene(int object, const Eigen::Isometry3d& world_T_object, double clearance_m,
                                          const std::unordered_set<int>& skip) {
  btCollisionObject* o = impl_->objects.at(object).get();
  const btTransform saved = o->getWorldTransform();
  o->setWorldTransform(ToBt(world_T_object));
  // Not an obstacle to itself.
  const bool touches = Touches(&impl_->collision, o, clearance_m, skip);
  o->setWorldTransform(saved);
  return touches;
}

bool CollisionChecker::LinksTouch(int a, const Eigen::Isometry3d& world_T_a, int b, const Eigen::Isometry3d& world_T_b,
                                  double clearance_m) {
  btCollisionObject* la = impl_->links.at(a).get();
  btCollisionObject* lb = impl_->links.at(b).get();
  if (!la || !lb) return false;
  la->setWorldTransform(ToBt(world_T_a));
  lb->setWorldTransform(ToBt(world_T_b));
  HitCallback hit(clearance_m);
  impl_->collision.contactPairTest(la, lb, hit);
  return hit.hit;
}

}  // namespace tts::world
