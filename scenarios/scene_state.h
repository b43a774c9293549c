#pragma once
// A plain snapshot of the scene at one instant: what relations and task conditions are computed
// from (scenarios/relations.h), so that they can be recomputed from any source of poses (the
// simulator, a dataset's object poses, perceived poses), not only from the live world. The
// simulated world produces it (world::World::SceneSnapshot); nothing in it refers to a
// simulator. Relations are functions of (RelationScene, SceneState): the scene says what the
// entities are (the model), the snapshot where everything is now (the data).

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "robots/robot_description.h"

namespace tts::scenarios {

struct ObjectState {
  std::string name;
  // The object's shape in its frame: one primitive centred on the frame, or, when `parts` is
  // not empty, those parts (Shape::link_T_shape is object_T_part) and `geometry` is unused.
  robots::Geometry geometry;
  std::vector<robots::Shape> parts;
  Eigen::Isometry3d world_T_object = Eigen::Isometry3d::Identity();
  // Taken out of the scene (a scripted perturbation): it holds nothing but apart / not_grasped.
  bool removed = false;
  // An object on a hinge (the scale's beam): its angle from the pose it had when hinged (rad,
  // right-handed about the hinge axis); none without a hinge.
  std::optional<double> hinge_angle_rad;
};

// The gripper's links (WorldConfig::hand_links), world frame.
struct GripperState {
  Eigen::Isometry3d world_T_hand = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d world_T_left_finger = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d world_T_right_finger = Eigen::Isometry3d::Identity();
};

struct SceneState {
  std::vector<ObjectState> objects;  // by world object index
  GripperState gripper;

  const ObjectState& object(int index) const { return objects.at(index); }
  int num_objects() const { return static_cast<int>(objects.size()); }
};

}  // namespace tts::scenarios
