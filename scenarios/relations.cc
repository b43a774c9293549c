#include "scenarios/relations.h"

#include <stdexcept>

namespace tts::scenarios {
namespace {

// Finger pads, in a finger link's frame (panda.urdf; hand.urdf follows it): the inner face is
// the plane y = 0, the pad spans x in [-0.01, 0.01] and z in [0.034, 0.056].
constexpr double kPadHalfWidth = 0.01;
constexpr double kPadCentreZ = 0.045;
constexpr double kPadHalfHeight = 0.011;

struct Hand {
  Eigen::Isometry3d world_T_hand;
  Eigen::Vector3d left_face, right_face;  // pad face centres, hand frame
};

Hand ReadHand(const GripperState& gripper) {
  Hand h;
  h.world_T_hand = gripper.world_T_hand;
  const Eigen::Isometry3d hand_T_world = h.world_T_hand.inverse();
  const Eigen::Vector3d pad(0, 0, kPadCentreZ);
  h.left_face = hand_T_world * (gripper.world_T_left_finger * pad);
  h.right_face = hand_T_world * (gripper.world_T_right_finger * pad);
  return h;
}

bool Removed(const SceneState& state, const RelationEntity& e) { return state.object(e.object).removed; }

bool FootprintsOverlap(const Aabb& a, const Aabb& b, const RelationTolerances& tol) {
  const double smaller = std::min(FootprintArea(a), FootprintArea(b));
  return smaller > 0 && FootprintOverlap(a, b) >= tol.min_overlap * smaller;
}

bool InHolds(const SceneState& state, const RelationScene& scene, const RelationEntity& x, const RelationEntity& y) {
  if (!y.container || x.object == y.object) return false;
  const Aabb box = EntityAabb(state, x, InteriorPose(state, y).inverse());
  const Eigen::Vector3d c = box.centre();
  return std::abs(c.x()) <= y.interior_size_m.x() / 2 && std::abs(c.y()) <= y.interior_size_m.y() / 2 &&
         box.min.z() >= -scene.tolerances.in_floor_m && box.min.z() < y.interior_size_m.z();
}

bool OnHolds(const SceneState& state, const RelationScene& scene, const RelationEntity& x, const RelationEntity& y) {
  if (x.object == y.object) return false;
  const Aabb a = EntityAabb(state, x), b = EntityAabb(state, y);
  return std::abs(a.min.z() - b.max.z()) <= scene.tolerances.on_gap_m && FootprintsOverlap(a, b, scene.tolerances);
}

bool OverHolds(const SceneState& state, const RelationScene& scene, const RelationEntity& x, const RelationEntity& y) {
  if (x.object == y.object) return false;
  const Aabb a = EntityAabb(state, x), b = EntityAabb(state, y);
  return a.min.z() > b.max.z() + scene.tolerances.on_gap_m && FootprintsOverlap(a, b, scene.tolerances);
}

bool GraspedHolds(const SceneState& state, const Hand& hand, const RelationEntity& x, const RelationTolerances& tol) {
  const Aabb box = EntityAabb(state, x, hand.world_T_hand.inverse());
  const double left = hand.left_face.y(), right = hand.right_face.y();  // left > right
  const double z = (hand.left_face.z() + hand.right_face.z()) / 2;
  const bool across_x = box.min.x() < kPadHalfWidth && box.max.x() > -kPadHalfWidth;
  const bool across_z = box.min.z() < z + kPadHalfHeight && box.max.z() > z - kPadHalfHeight;
  const double cy = box.centre().y();
  const bool between = cy >= right && cy <= left;
  const bool touches_both = box.max.y() >= left - tol.grasp_gap_m && box.min.y() <= right + tol.grasp_gap_m;
  return across_x && across_z && between && touches_both;
}

bool GripperOverHolds(const SceneState& state, const RelationEntity& x, const RelationTolerances& tol) {
  const Eigen::Vector3d tcp = GripperTcp(state.gripper);
  const Aabb box = EntityAabb(state, x);
  const double m = tol.over_xy_margin_m;
  return tcp.x() >= box.min.x() - m && tcp.x() <= box.max.x() + m && tcp.y() >= box.min.y() - m &&
         tcp.y() <= box.max.y() + m && tcp.z() > box.centre().z() && tcp.z() <= box.max.z() + tol.over_max_height_m;
}

std::string ScaleRelation(const SceneState& state, const ScaleBinding& s, bool flipped) {
  const ObjectState& beam = state.object(s.beam_object);
  if (!beam.hinge_angle_rad) throw std::invalid_argument("relations: object '" + beam.name + "' has no hinge");
  double a = *beam.hinge_angle_rad;
  if (flipped) a = -a;
  if (a < -s.level_tolerance_rad) return rel::kLower;
  if (a > s.level_tolerance_rad) return rel::kHigher;
  return rel::kLevel;
}

enum class PairKind { kScale, kScaleFlipped, kGripper, kObjects };

PairKind Classify(const RelationScene& scene, const std::string& x, const std::string& y) {
  if (scene.scale) {
    if (x == scene.scale->left_pan && y == scene.scale->right_pan) return PairKind::kScale;
    if (x == scene.scale->right_pan && y == scene.scale->left_pan) return PairKind::kScaleFlipped;
  }
  if (y == kGripper)
    throw std::invalid_argument("relations: the gripper is the subject of its relations, (gripper, r, " + x + ")");
  scene.Get(y);
  if (x == kGripper) return PairKind::kGripper;
  scene.Get(x);
  return PairKind::kObjects;
}

}  // namespace

const RelationEntity* RelationScene::Find(const std::string& name) const {
  for (const RelationEntity& e : entities)
    if (e.name == name) return &e;
  return nullptr;
}

const RelationEntity& RelationScene::Get(const std::string& name) const {
  const RelationEntity* e = Find(name);
  if (!e) throw std::out_of_range("relations: no entity named '" + name + "'");
  return *e;
}

Aabb EntityAabb(const SceneState& state, const RelationEntity& e, const Eigen::Isometry3d& frame_T_world) {
  const ObjectState& object = state.object(e.object);
  if (!e.object_box) return ObjectAabb(object, frame_T_world);
  // The corners of the part's box, carried into the frame.
  const Eigen::Isometry3d frame_T_object = frame_T_world * object.world_T_object;
  Aabb box;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d corner((i & 1) ? e.object_box->max.x() : e.object_box->min.x(),
                                 (i & 2) ? e.object_box->max.y() : e.object_box->min.y(),
                                 (i & 4) ? e.object_box->max.z() : e.object_box->min.z());
    const Eigen::Vector3d p = frame_T_object * corner;
    box.Extend({p, p});
  }
  return box;
}

Eigen::Isometry3d InteriorPose(const SceneState& state, const RelationEntity& container) {
  return state.object(container.object).world_T_object * container.object_T_interior;
}

bool ObjectGrasped(const SceneState& state, int object, const RelationTolerances& tol) {
  if (state.object(object).removed) return false;
  RelationEntity e;
  e.object = object;
  return GraspedHolds(state, ReadHand(state.gripper), e, tol);
}

bool ObjectLifted(const SceneState& state, const RelationScene& scene, int object) {
  if (!ObjectGrasped(state, object, scene.tolerances)) return false;
  RelationEntity x;
  x.object = object;
  const Aabb a = EntityAabb(state, x);
  if (a.min.z() <= scene.tolerances.on_gap_m) return false;  // on the table
  for (const RelationEntity& e : scene.entities) {
    if (e.object == object || Removed(state, e)) continue;
    if (OnHolds(state, scene, x, e)) return false;
    if (e.container && InHolds(state, scene, x, e) &&
        EntityAabb(state, x, InteriorPose(state, e).inverse()).min.z() <= scene.tolerances.on_gap_m)
      return false;  // resting on the container's floor
  }
  return true;
}

Eigen::Vector3d GripperTcp(const GripperState& gripper) {
  const Hand h = ReadHand(gripper);
  return h.world_T_hand * ((h.left_face + h.right_face) / 2);
}

double GripperGap(const GripperState& gripper) {
  const Hand h = ReadHand(gripper);
  return h.left_face.y() - h.right_face.y();
}

bool Holds(const SceneState& state, const RelationScene& scene, const relations::Triplet& c) {
  const std::string& r = c.relation;
  switch (Classify(scene, c.subject, c.object)) {
    case PairKind::kScale:
    case PairKind::kScaleFlipped:
      if (r != rel::kLower && r != rel::kLevel && r != rel::kHigher)
        throw std::invalid_argument("relations: " + c.ToString() + ": the pans' relations are lower, level, higher");
      return ScaleRelation(state, *scene.scale, c.subject != scene.scale->left_pan) == r;
    case PairKind::kGripper: {
      const RelationEntity& x = scene.Get(c.object);
      const bool grasped = !Removed(state, x) && GraspedHolds(state, ReadHand(state.gripper), x, scene.tolerances);
      if (r == rel::kGrasped) return grasped;
      if (r == rel::kNotGrasped) return !grasped;
      if (r == rel::kOver) return !grasped && !Removed(state, x) && GripperOverHolds(state, x, scene.tolerances);
      throw std::invalid_argument("relations: " + c.ToString() +
                                  ": the gripper's relations are grasped, not_grasped, over");
    }
    case PairKind::kObjects: {
      if (r != rel::kIn && r != rel::kOn && r != rel::kOver && r != rel::kApart)
        throw std::invalid_argument("relations: " + c.ToString() + ": object relations are on, in, over, apart");
      return CurrentRelation(state, scene, c.subject, c.object) == r;
    }
  }
  return false;
}

std::string CurrentRelation(const SceneState& state, const RelationScene& scene, const std::string& x_name,
                            const std::string& y_name) {
  switch (Classify(scene, x_name, y_name)) {
    case PairKind::kScale:
      return ScaleRelation(state, *scene.scale, false);
    case PairKind::kScaleFlipped:
      return ScaleRelation(state, *scene.scale, true);
    case PairKind::kGripper: {
      const RelationEntity& x = scene.Get(y_name);
      if (Removed(state, x)) return rel::kNotGrasped;
      if (GraspedHolds(state, ReadHand(state.gripper), x, scene.tolerances)) return rel::kGrasped;
      if (GripperOverHolds(state, x, scene.tolerances)) return rel::kOver;
      return rel::kNotGrasped;
    }
    case PairKind::kObjects: {
      const RelationEntity& x = scene.Get(x_name);
      const RelationEntity& y = scene.Get(y_name);
      if (Removed(state, x) || Removed(state, y)) return rel::kApart;
      if (InHolds(state, scene, x, y)) return rel::kIn;
      if (OnHolds(state, scene, x, y)) return rel::kOn;
      if (OverHolds(state, scene, x, y)) return rel::kOver;
      return rel::kApart;
    }
  }
  return rel::kApart;
}

}  // namespace tts::scenarios
