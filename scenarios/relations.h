#pragma once
// Ground truth of triplets: hold(o, c) for c = (x, r, y), computed by geometry (boxes,
// heights, the finger pads' poses) from a snapshot of the scene (scenarios/scene_state.h: the
// simulated world's true state, or poses from a dataset or from perception), over the
// vocabulary of ARCHITECTURE.md §5. docs/scenarios.md, "Relations", gives the same definitions.
//
// Object–object (x, r, y), with A(o) the world box of o (geometry.h), bottom/top its z range,
// F(o) its xy footprint, and eps = RelationTolerances:
//   in    y is a container and x has entered its interior: x's box centre, in the interior
//         frame, is inside the interior's x–y rectangle, and x's bottom is between the floor
//         (- in_floor_m) and the rim top.
//   on    x rests on y: |bottom(x) - top(y)| <= on_gap_m and F(x) ∩ F(y) covers at least
//         min_overlap of the smaller footprint. An object on two others is on each of them; a
//         block leaning against another (its bottom on the table) is not on it.
//   over  x is above y without touching: bottom(x) > top(y) + on_gap_m and the footprints
//         overlap as for on. A cube held above a box's rim is over the box, not in it.
//   apart none of the above.
// The current relation of a pair (CurrentRelation) is the first that holds of in, on, over,
// apart. Holds() tests exactly the named relation.
//
// Gripper–object (gripper, r, x), from the poses of the hand and its two finger links
// (GripperState; in the simulator WorldConfig::hand_links: panda_hand, panda_leftfinger and
// panda_rightfinger on the Panda; a finger link's origin lies on its pad's inner face):
//   grasped      x is between the pads and both pads touch it: in the hand frame, A(x)
//                overlaps the pads' x–z rectangle, and spans the gap between the pad faces
//                to within grasp_gap_m on each side.
//   over         not grasped, and the TCP (midway between the pad centres) is above x: its
//                xy within F(x) grown by over_xy_margin_m, its height above x's box centre
//                and at most over_max_height_m above top(x). (The pre-grasp pose.)
//   not_grasped  not grasped (it also holds while the gripper is over x).
// The current relation is the first that holds of grasped, over, not_grasped.
//
// Scale (left_pan, r, right_pan), from the beam's hinge angle a (ObjectState::hinge_angle_rad,
// rad, about the hinge axis; a > 0 raises the left pan): lower if a < -tol, higher if a > tol,
// level otherwise, with tol the scenario's level_tolerance_rad.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "common/relations/triplet.h"
#include "common/relations/vocabulary.h"
#include "scenarios/geometry.h"
#include "scenarios/scene_state.h"

namespace tts::scenarios {

// The vocabulary and the gripper's name: common/relations/vocabulary.h.
namespace rel = relations;
using relations::kGripper;

struct RelationTolerances {
  double on_gap_m = 0.01;
  double min_overlap = 0.1;  // fraction of the smaller footprint
  double in_floor_m = 0.01;
  double grasp_gap_m = 0.004;
  double over_xy_margin_m = 0.02;
  double over_max_height_m = 0.30;
};

// Something relations are about: a world object, or a container inside one (a scale's pan).
struct RelationEntity {
  std::string name;
  int object = -1;  // object index (SceneState::objects, the world's)
  // A container's interior: a box whose frame sits at the centre of the floor's top surface
  // (z up, in object_T_interior), of size x, y inside the walls and z from floor to rim top.
  bool container = false;
  Eigen::Isometry3d object_T_interior = Eigen::Isometry3d::Identity();
  Eigen::Vector3d interior_size_m = Eigen::Vector3d::Zero();
  // A pan is a part of a bigger object (the beam): its box is this box in the object frame
  // rather than the whole object's. Empty: the object's own box.
  std::optional<Aabb> object_box;
};

struct ScaleBinding {
  std::string left_pan = "left_pan", right_pan = "right_pan";
  int beam_object = -1;  // has the hinge
  double level_tolerance_rad = 0.04;
};

struct RelationScene {
  std::vector<RelationEntity> entities;
  std::optional<ScaleBinding> scale;
  RelationTolerances tolerances;

  const RelationEntity* Find(const std::string& name) const;  // nullptr if none
  const RelationEntity& Get(const std::string& name) const;   // throws std::out_of_range
};

// Every function below reads the scene at one instant from `state`.

// hold(o, c). Throws std::invalid_argument for a relation outside the vocabulary or one that
// does not apply to the pair (e.g. (gripper, on, x)), std::out_of_range for an unknown name.
// A removed object holds nothing but apart / not_grasped.
bool Holds(const SceneState& state, const RelationScene& scene, const relations::Triplet& c);
// The relation of the pair now, as defined above (first that holds).
std::string CurrentRelation(const SceneState& state, const RelationScene& scene, const std::string& x,
                            const std::string& y);

// The parts of the definitions, for triggers and the expert.
Aabb EntityAabb(const SceneState& state, const RelationEntity& e,
                const Eigen::Isometry3d& frame_T_world = Eigen::Isometry3d::Identity());
Eigen::Isometry3d InteriorPose(const SceneState& state, const RelationEntity& container);  // world_T_interior
bool ObjectGrasped(const SceneState& state, int object, const RelationTolerances& tol = {});
// Grasped and off every support: its bottom is more than on_gap_m above the table and it is
// on no other entity of the scene.
bool ObjectLifted(const SceneState& state, const RelationScene& scene, int object);
// The TCP point midway between the pads' centres and the gap between the pad faces (m).
Eigen::Vector3d GripperTcp(const GripperState& gripper);
double GripperGap(const GripperState& gripper);

}  // namespace tts::scenarios
