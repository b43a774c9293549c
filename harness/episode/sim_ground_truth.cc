#include "harness/episode/sim_ground_truth.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unordered_set>

#include "harness/world/collision_checker.h"
#include "robots/bullet/bullet_robot.h"
#include "robots/urdf_parser.h"
#include "scenarios/task.h"

// Choices made here (the header leaves them open):
// - A compound object (a box, the scale's beam) is reported with the axis-aligned bounding box
//   of its parts in the object frame as a box geometry, and world_T_object is moved to the
//   centre of that box, so that the geometry is centred on the pose as for primitives.
// - Objects() also lists the task's containers that are parts of another object (the scale's
//   left_pan / right_pan), named as in triplets, with their interior (floor top to rim top,
//   inside the walls) as the box and mass 0. Removed objects are listed with present = false.
// - ArmCollisionFree runs in a collision world of its own (world::CollisionChecker, never the
//   dynamics world): robot
//   links posed by forward kinematics at q with the fingers at their current opening, the
//   table and every present object at its current pose. An object now held between the pads
//   moves with the hand and is checked against the scene (not against the fingers). Contacts
//   closer than a clearance count as collisions; hand and fingers are also checked against the
//   three links nearest the base. Other self-collisions are not checked.
//   (kClearanceM / kHeldClearanceM below.)
// - When the world's robot is not the arm the expert plans for (the human hand:
//   WorldConfig::ghost_arm_urdf is set), the checks pose that arm (the Panda of panda.urdf) at
//   q instead, its fingers at the hand's opening, and the hand's own multibody takes no part:
//   the hand moves where the ghost arm's TCP goes, so a motion free for the ghost's hand is
//   free for the human hand, whose shapes stay close to the Franka Hand's envelope.

namespace tts::episode {
namespace {

using controllers::ObjectTruth;

// Contacts closer than this count as collisions: robot links, and (larger, since a held
// object swings a little in the pads and the arm tracks its targets with a lag) held objects.
constexpr double kClearanceM = 0.005;
constexpr double kHeldClearanceM = 0.015;

// Box of a primitive at frame_T_shape, in the frame.
void ExtendAabb(const robots::Geometry& g, const Eigen::Isometry3d& frame_T_shape, Eigen::Vector3d* lo,
                Eigen::Vector3d* hi) {
  Eigen::Vector3d half;
  switch (g.type) {
    case robots::Geometry::Type::kBox:
      half = g.box_size_m / 2;
      break;
    case robots::Geometry::Type::kSphere:
      half.setConstant(g.radius_m);
      break;
    case robots::Geometry::Type::kCylinder:
      half << g.radius_m, g.radius_m, g.length_m / 2;
      break;
    case robots::Geometry::Type::kCapsule:
      half << g.radius_m, g.radius_m, g.length_m / 2 + g.radius_m;
      break;
    default:
      half.setZero();
      break;
  }
  const Eigen::Vector3d extent = frame_T_shape.linear().cwiseAbs() * half;
  *lo = lo->cwiseMin(frame_T_shape.translation() - extent);
  *hi = hi->cwiseMax(frame_T_shape.translation() + extent);
}

Eigen::Isometry3d JointMotion(const robots::Joint& j, double q) {
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  if (j.type == robots::JointType::kRevolute || j.type == robots::JointType::kContinuous)
    m.linear() = Eigen::AngleAxisd(q, j.axis).toRotationMatrix();
  else if (j.type == robots::JointType::kPrismatic)
    m.translation() = q * j.axis;
  return m;
}

}  // namespace

struct SimGroundTruth::Impl {
  std::unique_ptr<world::CollisionChecker> collision;               // the scene and the checked arm's links
  std::vector<Eigen::Vector3d> object_box_centre, object_box_size;  // per world object, object frame

  // The arm checked: the world's robot, or the ghost arm (then loaded here).
  bool ghost = false;
  robots::RobotDescription ghost_arm;
  const robots::RobotDescription* robot = nullptr;
  std::vector<int> arm_joint;    // description joint index of arm joint i
  std::vector<int> world_joint;  // per joint of *robot: the world robot's joint it reads now, or -1
  int hand_link = -1;
  std::vector<int> hand_side;  // hand + finger links
  std::vector<int> base_side;  // links 0..2
  // The world robot's hand, TCP and finger joints; for the ghost, its tcp_T_hand.
  int world_hand_link = -1, world_tcp_link = -1;
  int world_left_joint = -1, world_right_joint = -1;
  Eigen::Isometry3d tcp_T_hand = Eigen::Isometry3d::Identity();

  // Link frames in the world at arm joints q, the other joints as they are now.
  std::vector<Eigen::Isometry3d> LinkPoses(const world::World& w, const Eigen::Matrix<double, 7, 1>& q) const {
    std::vector<double> value(robot->joints.size(), 0.0);
    for (size_t j = 0; j < robot->joints.size(); ++j)
      if (robot->joints[j].movable() && world_joint[j] >= 0) value[j] = w.robot().JointPosition(world_joint[j]);
    for (int i = 0; i < 7; ++i) value[arm_joint[i]] = q[i];
    std::vector<Eigen::Isometry3d> pose(robot->links.size(), w.config().world_T_robot_base);
    for (size_t l = 1; l < robot->links.size(); ++l) {
      const int j = robot->links[l].parent_joint;
      if (j < 0) continue;
      const robots::Joint& joint = robot->joints[j];
      pose[l] = pose[joint.parent_link] * joint.parent_T_joint * JointMotion(joint, value[j]);
    }
    return pose;
  }

  // The scene up to date in the checker, and the boxes of objects added since the last call.
  void Sync(const world::World& w) {
    for (int i = static_cast<int>(object_box_centre.size()); i < w.num_objects(); ++i) {
      const world::ObjectSpec& spec = w.object_spec(i);
      std::vector<robots::Shape> parts = spec.parts;
      if (parts.empty()) parts.push_back({spec.geometry, Eigen::Isometry3d::Identity(), spec.rgba});
      Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
      for (const robots::Shape& p : parts) ExtendAabb(p.geometry, p.link_T_shape, &lo, &hi);
      object_box_centre.push_back((lo + hi) / 2);
      object_box_size.push_back(hi - lo);
    }
    collision->Sync();
  }

  // Objects now between the finger pads (held), by world object index.
  std::vector<int> HeldObjects(const world::World& w) const {
    std::vector<int> held;
    const robots::BulletRobot& r = w.robot();
    const double width = r.JointPosition(world_left_joint) + r.JointPosition(world_right_joint);
    if (width > 0.075) return held;
    const Eigen::Isometry3d tcp_T_world = r.LinkPose(world_tcp_link).inverse();
    for (int i = 0; i < w.num_objects(); ++i) {
      if (w.ObjectRemoved(i) || w.object_spec(i).mass_kg <= 0) continue;
      const Eigen::Vector3d p = tcp_T_world * (w.ObjectPose(i) * object_box_centre[i]);
      if (std::abs(p.x()) < 0.03 && std::abs(p.y()) < width / 2 + 0.01 && std::abs(p.z()) < 0.05) held.push_back(i);
    }
    return held;
  }

  // The world robot's hand now, as the checked arm's hand link would be.
  Eigen::Isometry3d HandNow(const world::World& w) const {
    return ghost ? w.robot().LinkPose(world_tcp_link) * tcp_T_hand : w.robot().LinkPose(world_hand_link);
  }
};

SimGroundTruth::SimGroundTruth(const world::World* world, const scenarios::Task* task)
    : world_(world), task_(task), impl_(std::make_unique<Impl>()) {
  if (!world_) throw std::invalid_argument("SimGroundTruth: world is null");
  Impl& m = *impl_;
  const world::WorldConfig& c = world_->config();
  const robots::RobotDescription& world_robot = world_->robot().description();
  m.ghost = !c.ghost_arm_urdf.empty();
  if (m.ghost) m.ghost_arm = robots::LoadUrdfFile(c.ghost_arm_urdf);
  m.robot = m.ghost ? &m.ghost_arm : &world_robot;
  const robots::RobotDescription& d = *m.robot;
  const world::HandLinks& arm_links = m.ghost ? c.ghost_arm_hand_links : c.hand_links;
  for (int i = 1; i <= 7; ++i) m.arm_joint.push_back(d.JointIndex("panda_joint" + std::to_string(i)));
  m.hand_link = d.LinkIndex(arm_links.hand);
  m.world_hand_link = world_robot.LinkIndex(c.hand_links.hand);
  m.world_tcp_link = world_robot.LinkIndex(c.hand_links.tcp);
  m.world_left_joint = world_robot.links[world_robot.LinkIndex(c.hand_links.left_finger)].parent_joint;
  m.world_right_joint = world_robot.links[world_robot.LinkIndex(c.hand_links.right_finger)].parent_joint;
  // Joint values not set from q: the world robot's own (the fingers), or for the ghost the
  // hand's finger joints on the ghost's fingers.
  m.world_joint.assign(d.joints.size(), -1);
  if (m.ghost) {
    m.world_joint[d.links[d.LinkIndex(arm_links.left_finger)].parent_joint] = m.world_left_joint;
    m.world_joint[d.links[d.LinkIndex(arm_links.right_finger)].parent_joint] = m.world_right_joint;
  } else {
    for (size_t j = 0; j < d.joints.size(); ++j) m.world_joint[j] = static_cast<int>(j);
  }
  m.collision = std::make_unique<world::CollisionChecker>(world_, d);
  for (const std::string* name : {&arm_links.hand, &arm_links.left_finger, &arm_links.right_finger})
    m.hand_side.push_back(d.LinkIndex(*name));
  for (const char* name : {"panda_link0", "panda_link1", "panda_link2"}) m.base_side.push_back(d.LinkIndex(name));
  if (m.ghost) {
    const std::vector<Eigen::Isometry3d> pose = m.LinkPoses(*world_, Eigen::Matrix<double, 7, 1>::Zero());
    m.tcp_T_hand = pose[d.LinkIndex(arm_links.tcp)].inverse() * pose[m.hand_link];
  }
}

SimGroundTruth::~SimGroundTruth() = default;

Eigen::Isometry3d SimGroundTruth::world_T_base() const { return world_->config().world_T_robot_base; }

std::vector<ObjectTruth> SimGroundTruth::Objects() const {
  impl_->Sync(*world_);
  std::vector<ObjectTruth> out;
  for (int i = 0; i < world_->num_objects(); ++i) {
    const world::ObjectSpec& spec = world_->object_spec(i);
    ObjectTruth o;
    o.name = spec.name;
    o.mass_kg = spec.mass_kg;
    o.present = !world_->ObjectRemoved(i);
    o.world_T_object = world_->ObjectPose(i);
    if (spec.parts.empty()) {
      o.geometry = spec.geometry;
    } else {
      o.geometry.type = robots::Geometry::Type::kBox;
      o.geometry.box_size_m = impl_->object_box_size[i];
      o.world_T_object = o.world_T_object * Eigen::Translation3d(impl_->object_box_centre[i]);
    }
    out.push_back(o);
  }
  if (task_) {
    for (const scenarios::RelationEntity& e : task_->relation_scene().entities) {
      // Only containers that are parts of another object (the pans of the beam).
      if (!e.container || e.object < 0 || world_->object_spec(e.object).name == e.name) continue;
      ObjectTruth o;
      o.name = e.name;
      o.mass_kg = 0.0;
      o.present = !world_->ObjectRemoved(e.object);
      o.geometry.type = robots::Geometry::Type::kBox;
      o.geometry.box_size_m = e.interior_size_m;
      Eigen::Isometry3d world_T_interior = world_->ObjectPose(e.object) * e.object_T_interior;
      o.world_T_object = world_T_interior * Eigen::Translation3d(0, 0, e.interior_size_m.z() / 2);
      out.push_back(o);
    }
  }
  return out;
}

ObjectTruth SimGroundTruth::Object(const std::string& name) const {
  for (ObjectTruth& o : Objects())
    if (o.name == name) return o;
  throw std::out_of_range("ground truth: no object named '" + name + "'");
}

std::vector<relations::Triplet> SimGroundTruth::Goal() const {
  return task_ ? task_->goal() : std::vector<relations::Triplet>{};
}

std::vector<relations::Triplet> SimGroundTruth::Relations() const {
  return task_ ? task_->TrueRelations(world_->SceneSnapshot()) : std::vector<relations::Triplet>{};
}

bool SimGroundTruth::ArmCollisionFree(const Eigen::Matrix<double, 7, 1>& q,
                                      const std::vector<std::string>& ignore) const {
  Impl& m = *impl_;
  m.Sync(*world_);
  std::unordered_set<int> ignored;
  for (const std::string& name : ignore) {
    try {
      ignored.insert(world_->ObjectIndex(name));
    } catch (const std::out_of_range&) {
      // A name that is not a world object (a pan, "table") ignores nothing.
    }
  }
  const std::vector<Eigen::Isometry3d> pose = m.LinkPoses(*world_, q);

  // Held objects move with the hand; they are left out as obstacles and checked as movers.
  const std::vector<int> held = m.HeldObjects(*world_);
  const Eigen::Isometry3d hand_now = m.HandNow(*world_);
  std::vector<std::pair<int, Eigen::Isometry3d>> movers;
  std::unordered_set<int> skip = ignored;
  for (int i : held) {
    skip.insert(i);
    if (!ignored.count(i)) movers.push_back({i, pose[m.hand_link] * hand_now.inverse() * world_->ObjectPose(i)});
  }

  for (size_t l = 1; l < pose.size(); ++l)  // link 0 stands on the table
    if (m.collision->LinkTouchesScene(static_cast<int>(l), pose[l], kClearanceM, skip)) return false;
  // Not an obstacle to itself or the hand: skip holds it.
  for (const auto& [i, world_T_object] : movers)
    if (m.collision->ObjectTouchesScene(i, world_T_object, kHeldClearanceM, skip)) return false;

  // Hand against the base links.
  for (int a : m.hand_side)
    for (int b : m.base_side)
      if (m.collision->LinksTouch(a, pose[a], b, pose[b], kClearanceM)) return false;
  return true;
}

}  // namespace tts::episode
