#include "harness/world/world.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unordered_map>

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletDynamics/ConstraintSolver/btHingeConstraint.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include "robots/bullet/bullet_robot.h"
#include "robots/bullet/collision_shapes.h"
#include "robots/bullet/eigen_bullet.h"
#include "robots/urdf_parser.h"

namespace tts::world {

using robots::ToBt;
using robots::ToEigen;

namespace {

void ApplyMaterial(btCollisionObject* object, const ContactMaterial& m) {
  object->setFriction(m.lateral_friction);
  object->setSpinningFriction(m.spinning_friction);
  object->setRollingFriction(m.rolling_friction);
  object->setRestitution(m.restitution);
  if (m.contact_stiffness > 0) object->setContactStiffnessAndDamping(m.contact_stiffness, m.contact_damping);
  if (m.friction_anchor)
    object->setCollisionFlags(object->getCollisionFlags() | btCollisionObject::CF_HAS_FRICTION_ANCHOR);
}

}  // namespace

HandLinks HumanHandLinks() {
  HandLinks h;
  h.hand = "hand_palm";
  h.left_finger = "hand_finger";
  h.right_finger = "hand_thumb";
  h.tcp = "hand_tcp";
  h.camera_mount = "hand_wrist_camera";
  return h;
}

// Bullet's world and the bodies it does not own. Declaration order is destruction order in
// reverse: bodies go before the world, the world before its dispatcher and solver.
struct World::Impl {
  btDefaultCollisionConfiguration collision_config;
  btCollisionDispatcher dispatcher{&collision_config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld dynamics{&dispatcher, &broadphase, &solver, &collision_config};
  robots::ShapeStore shapes;
  std::unique_ptr<btRigidBody> table;
  std::unique_ptr<btRigidBody> floor;
  std::vector<std::unique_ptr<btRigidBody>> objects;
  std::vector<std::unique_ptr<btHingeConstraint>> hinges;  // per object, may be null
  struct HingeFrame {
    Eigen::Vector3d axis_world = Eigen::Vector3d::UnitX();
    Eigen::Matrix3d initial_rotation = Eigen::Matrix3d::Identity();
  };
  std::vector<HingeFrame> hinge_frames;  // per object

  std::unique_ptr<btRigidBody> AddStaticBox(const Eigen::Vector3d& size, const Eigen::Vector3d& centre,
                                            const ContactMaterial& material) {
    robots::Geometry box;
    box.box_size_m = size;
    btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, shapes.Make(box));
    auto body = std::make_unique<btRigidBody>(info);
    btTransform t;
    t.setIdentity();
    t.setOrigin(ToBt(centre));
    body->setWorldTransform(t);
    ApplyMaterial(body.get(), material);
    dynamics.addRigidBody(body.get());
    return body;
  }

  ~Impl() {
    for (auto& h : hinges)
      if (h) dynamics.removeConstraint(h.get());
    for (auto& o : objects) dynamics.removeRigidBody(o.get());
    if (table) dynamics.removeRigidBody(table.get());
    if (floor) dynamics.removeRigidBody(floor.get());
  }
};

World::World(const WorldConfig& config) : config_(config), impl_(std::make_unique<Impl>()) {
  const PhysicsConfig& p = config_.physics;
  btMultiBodyDynamicsWorld& dyn = impl_->dynamics;
  dyn.setGravity(btVector3(0, 0, -p.gravity_mps2));
  btContactSolverInfo& info = dyn.getSolverInfo();
  info.m_numIterations = p.solver_iterations;
  info.m_leastSquaresResidualThreshold = p.solver_residual_threshold;
  info.m_erp = p.erp;
  info.m_erp2 = p.contact_erp;
  info.m_frictionERP = p.friction_erp;
  info.m_splitImpulse = p.split_impulse;
  info.m_splitImpulsePenetrationThreshold = p.split_impulse_threshold_m;
  info.m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS;

  const Eigen::Vector3d table_size(config_.table_size_m.x(), config_.table_size_m.y(), config_.table_thickness_m);
  impl_->table = impl_->AddStaticBox(
      table_size,
      Eigen::Vector3d(config_.table_centre_m.x(), config_.table_centre_m.y(), -config_.table_thickness_m / 2), p.table);
  impl_->floor =
      impl_->AddStaticBox(Eigen::Vector3d(6, 6, 0.1), Eigen::Vector3d(0, 0, config_.floor_z_m - 0.05), p.table);
  entities_.push_back({1, "table", EntityKind::kTable, 0});

  robots::BulletRobotOptions options;
  options.world_T_base = config_.world_T_robot_base;
  options.time_step_s = p.time_step_s;
  robot_ = std::make_unique<robots::BulletRobot>(robots::LoadUrdfFile(config_.robot_urdf), &dyn, options);
  const robots::RobotDescription& robot = robot_->description();
  for (size_t l = 0; l < robot.links.size(); ++l) {
    entities_.push_back({static_cast<uint16_t>(entities_.size() + 1), robot.links[l].name, EntityKind::kRobotLink,
                         static_cast<int>(l)});
    btMultiBodyLinkCollider* collider = robot_->Collider(static_cast<int>(l));
    if (!collider) continue;
    const bool finger =
        robot.links[l].name == config_.hand_links.left_finger || robot.links[l].name == config_.hand_links.right_finger;
    ApplyMaterial(collider, finger ? p.finger_pads : p.robot_links);
  }
}

World::~World() {
  robot_.reset();  // removes itself from the Bullet world, which must still exist
}

int World::AddObject(const ObjectSpec& spec) {
  if (spec.mass_kg < 0) throw std::invalid_argument("object '" + spec.name + "': negative mass");
  for (const ObjectSpec& o : objects_)
    if (o.name == spec.name) throw std::invalid_argument("object name '" + spec.name + "' is used twice");
  if (!spec.part_segments.empty() && spec.part_segments.size() != spec.parts.size())
    throw std::invalid_argument("object '" + spec.name + "': part_segments must name every part (" +
                                std::to_string(spec.parts.size()) + "), got " +
                                std::to_string(spec.part_segments.size()));
  // Bullet's body frame is the centre of mass; shapes sit in it at com_T_object · object_T_part.
  Eigen::Isometry3d object_T_com = Eigen::Isometry3d::Identity();
  if (spec.com_m) {
    object_T_com.translation() = *spec.com_m;
  } else if (!spec.parts.empty()) {
    double volume = 0;
    Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
    for (const robots::Shape& part : spec.parts) {
      const double v = robots::Volume(part.geometry);
      volume += v;
      weighted += v * part.link_T_shape.translation();
    }
    if (volume > 0) object_T_com.translation() = weighted / volume;
  }
  btCollisionShape* shape;
  if (spec.parts.empty() && !spec.com_m) {
    shape = impl_->shapes.Make(spec.geometry);
  } else {
    std::vector<robots::Shape> parts = spec.parts;
    if (parts.empty()) parts.push_back({spec.geometry, Eigen::Isometry3d::Identity(), spec.rgba});
    shape = impl_->shapes.MakeCompound(parts, object_T_com.inverse());
  }
  btVector3 inertia(0, 0, 0);
  if (spec.mass_kg > 0) shape->calculateLocalInertia(spec.mass_kg, inertia);
  btRigidBody::btRigidBodyConstructionInfo info(spec.mass_kg, nullptr, shape, inertia);
  auto body = std::make_unique<btRigidBody>(info);
  body->setWorldTransform(ToBt(spec.pose * object_T_com));
  body->setDamping(0.0, spec.angular_damping);
  if (!config_.physics.allow_sleeping) body->setActivationState(DISABLE_DEACTIVATION);
  ApplyMaterial(body.get(), spec.material.value_or(config_.physics.object_default));
  impl_->dynamics.addRigidBody(body.get());
  impl_->objects.push_back(std::move(body));
  impl_->hinges.emplace_back();
  impl_->hinge_frames.emplace_back();
  objects_.push_back(spec);
  object_T_com_.push_back(object_T_com);
  removed_.push_back(false);
  const int index = static_cast<int>(objects_.size()) - 1;
  const auto id = static_cast<uint16_t>(entities_.size() + 1);
  entities_.push_back({id, spec.name, EntityKind::kObject, index});
  object_entity_id_.push_back(id);
  std::vector<uint16_t> part_ids(spec.parts.size(), id);
  for (size_t p = 0; p < spec.part_segments.size(); ++p) {
    const std::string& name = spec.part_segments[p];
    if (name.empty()) continue;
    const std::optional<uint16_t> existing = ObjectPartEntityId(index, name);
    if (existing) {
      part_ids[p] = *existing;
    } else {
      part_ids[p] = static_cast<uint16_t>(entities_.size() + 1);
      entities_.push_back({part_ids[p], name, EntityKind::kObjectPart, index});
    }
  }
  part_entity_id_.push_back(std::move(part_ids));
  return index;
}

void World::RemoveObject(int object) {
  if (removed_.at(object)) return;
  if (impl_->hinges[object]) {
    impl_->dynamics.removeConstraint(impl_->hinges[object].get());
    impl_->hinges[object].reset();
  }
  impl_->dynamics.removeRigidBody(impl_->objects[object].get());
  removed_[object] = true;
}

bool World::ObjectRemoved(int object) const { return removed_.at(object); }

void World::AddHinge(int object, const Eigen::Vector3d& pivot_world, const Eigen::Vector3d& axis_world) {
  btRigidBody* body = impl_->objects.at(object).get();
  if (impl_->hinges[object]) throw std::invalid_argument("object '" + objects_[object].name + "' has a hinge already");
  const Eigen::Isometry3d com_T_world = ToEigen(body->getWorldTransform()).inverse();
  const Eigen::Vector3d pivot = com_T_world * pivot_world;
  const Eigen::Vector3d axis = com_T_world.linear() * axis_world.normalized();
  auto hinge = std::make_unique<btHingeConstraint>(*body, ToBt(pivot), ToBt(axis));
  impl_->dynamics.addConstraint(hinge.get(), /*disableCollisionsBetweenLinkedBodies=*/true);
  body->setActivationState(DISABLE_DEACTIVATION);  // a balance must respond to small loads
  impl_->hinges[object] = std::move(hinge);
  impl_->hinge_frames[object] = {axis_world.normalized(), ObjectPose(object).linear()};
}

scenarios::SceneState World::SceneSnapshot() const {
  scenarios::SceneState state;
  state.objects.reserve(objects_.size());
  for (size_t o = 0; o < objects_.size(); ++o) {
    const int i = static_cast<int>(o);
    scenarios::ObjectState s;
    s.name = objects_[o].name;
    s.geometry = objects_[o].geometry;
    s.parts = objects_[o].parts;
    s.world_T_object = ObjectPose(i);
    s.removed = removed_[o];
    if (impl_->hinges[o]) s.hinge_angle_rad = HingeAngle(i);
    state.objects.push_back(std::move(s));
  }
  const robots::RobotDescription& d = robot_->description();
  state.gripper.world_T_hand = robot_->LinkPose(d.LinkIndex(config_.hand_links.hand));
  state.gripper.world_T_left_finger = robot_->LinkPose(d.LinkIndex(config_.hand_links.left_finger));
  state.gripper.world_T_right_finger = robot_->LinkPose(d.LinkIndex(config_.hand_links.right_finger));
  return state;
}

double World::HingeAngle(int object) const {
  if (!impl_->hinges.at(object)) throw std::invalid_argument("object '" + objects_.at(object).name + "' has no hinge");
  const Impl::HingeFrame& f = impl_->hinge_frames[object];
  const Eigen::AngleAxisd turn(ObjectPose(object).linear() * f.initial_rotation.transpose());
  return turn.angle() * (turn.axis().dot(f.axis_world) >= 0 ? 1.0 : -1.0);
}

void World::AddPreStepHook(std::function<void(double)> hook) { pre_step_hooks_.push_back(std::move(hook)); }

void World::Step() {
  const double dt = config_.physics.time_step_s;
  for (auto& hook : pre_step_hooks_) hook(dt);
  impl_->dynamics.stepSimulation(dt, 0, dt);
  robot_->RefreshPoses();
  ++step_count_;
}

const Entity& World::EntityById(uint16_t id) const {
  if (id == 0 || id > entities_.size()) throw std::out_of_range("no entity with id " + std::to_string(id));
  return entities_[id - 1];
}

const ObjectSpec& World::object_spec(int object) const { return objects_.at(object); }

int World::ObjectIndex(const std::string& name) const {
  for (size_t i = 0; i < objects_.size(); ++i)
    if (objects_[i].name == name) return static_cast<int>(i);
  throw std::out_of_range("the world has no object named '" + name + "'");
}

uint16_t World::ObjectEntityId(int object) const {
  if (object < 0 || object >= num_objects()) throw std::out_of_range("no object " + std::to_string(object));
  return object_entity_id_[object];
}

std::optional<uint16_t> World::ObjectPartEntityId(int object, const std::string& part) const {
  for (const Entity& e : entities_)
    if (e.kind == EntityKind::kObjectPart && e.index == object && e.name == part) return e.id;
  return std::nullopt;
}

uint16_t World::RobotLinkEntityId(int link) const {
  return static_cast<uint16_t>(2 + link);  // the table is 1, links follow in URDF order
}

Eigen::Isometry3d World::ObjectPose(int object) const {
  return ToEigen(impl_->objects.at(object)->getWorldTransform()) * object_T_com_[object].inverse();
}

Eigen::Vector3d World::ObjectLinearVelocity(int object) const {
  return ToEigen(impl_->objects.at(object)->getLinearVelocity());
}

void World::SetObjectPose(int object, const Eigen::Isometry3d& world_T_object) {
  btRigidBody* body = impl_->objects.at(object).get();
  body->setWorldTransform(ToBt(world_T_object * object_T_com_.at(object)));
  body->activate(true);
  body->setLinearVelocity(btVector3(0, 0, 0));
  body->setAngularVelocity(btVector3(0, 0, 0));
  body->clearForces();
}

std::vector<std::pair<int, int>> World::RobotObjectContacts() const {
  std::unordered_map<const btCollisionObject*, int> link_of, object_of;
  for (int l = 0; l < static_cast<int>(robot_->description().links.size()); ++l)
    if (const btCollisionObject* c = robot_->Collider(l)) link_of[c] = l;
  for (int o = 0; o < num_objects(); ++o)
    if (!removed_[o]) object_of[impl_->objects[o].get()] = o;
  std::vector<std::pair<int, int>> out;
  btCollisionDispatcher& dispatcher = impl_->dispatcher;
  for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
    bool touching = false;
    for (int p = 0; p < manifold->getNumContacts() && !touching; ++p)
      touching = manifold->getContactPoint(p).getDistance() <= 0.001;
    if (!touching) continue;
    const btCollisionObject* a = manifold->getBody0();
    const btCollisionObject* b = manifold->getBody1();
    if (link_of.count(b)) std::swap(a, b);
    const auto link = link_of.find(a);
    const auto object = object_of.find(b);
    if (link != link_of.end() && object != object_of.end()) out.emplace_back(link->second, object->second);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<VisualShape> World::VisualShapes() const {
  std::vector<VisualShape> out;
  VisualShape table;
  table.geometry.type = robots::Geometry::Type::kBox;
  table.geometry.box_size_m << config_.table_size_m, config_.table_thickness_m;
  table.world_T_shape.translation() << config_.table_centre_m, -config_.table_thickness_m / 2;
  table.rgba = config_.table_rgba;
  table.id = 1;
  out.push_back(table);
  const robots::RobotDescription& robot = robot_->description();
  for (size_t l = 0; l < robot.links.size(); ++l) {
    const Eigen::Isometry3d world_T_link = robot_->LinkPose(static_cast<int>(l));
    for (const robots::Shape& s : robot.links[l].visuals)
      out.push_back({s.geometry, world_T_link * s.link_T_shape, s.rgba, RobotLinkEntityId(static_cast<int>(l))});
  }
  for (size_t o = 0; o < objects_.size(); ++o) {
    if (removed_[o]) continue;
    const ObjectSpec& spec = objects_[o];
    const Eigen::Isometry3d world_T_object = ObjectPose(static_cast<int>(o));
    if (spec.parts.empty())
      out.push_back({spec.geometry, world_T_object, spec.rgba, ObjectEntityId(static_cast<int>(o))});
    for (size_t p = 0; p < spec.parts.size(); ++p) {
      const robots::Shape& part = spec.parts[p];
      out.push_back({part.geometry, world_T_object * part.link_T_shape, part.rgba, part_entity_id_[o][p]});
    }
  }
  return out;
}

std::string World::HealthProblem() const {
  const robots::RobotDescription& robot = robot_->description();
  for (size_t j = 0; j < robot.joints.size(); ++j) {
    const robots::Joint& joint = robot.joints[j];
    if (!joint.movable()) continue;
    const double q = robot_->JointPosition(static_cast<int>(j));
    if (!std::isfinite(q) || !std::isfinite(robot_->JointVelocity(static_cast<int>(j))))
      return "joint '" + joint.name + "' is not finite";
    constexpr double kLimitSlack = 0.05;  // rad or m; the limit constraint is soft
    if (joint.type != robots::JointType::kContinuous &&
        (q < joint.lower - kLimitSlack || q > joint.upper + kLimitSlack))
      return "joint '" + joint.name + "' at " + std::to_string(q) + " is beyond its limits";
  }
  for (size_t o = 0; o < objects_.size(); ++o) {
    if (removed_[o]) continue;
    const Eigen::Vector3d p = ObjectPose(static_cast<int>(o)).translation();
    if (!p.allFinite()) return "object '" + objects_[o].name + "' has a non-finite pose";
    const Eigen::Vector2d d = (p.head<2>() - config_.table_centre_m).cwiseAbs();
    const bool over_table = (d.array() < config_.table_size_m.array() / 2).all();
    if (over_table && p.z() < -config_.table_thickness_m)
      return "object '" + objects_[o].name + "' went through the table";
  }
  return "";
}

}  // namespace tts::world
