#pragma once
// The simulator's true state, read-only, for privileged controllers only (the scripted
// expert). Learned and baseline controllers never receive one. Frames: world (table top is
// z = 0); the robot base pose is given so poses can be put in the base frame.

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "common/relations/triplet.h"
#include "robots/robot_description.h"

namespace tts::controllers {

using relations::Triplet;  // subgoals, goals and relations are triplets

struct ObjectTruth {
  std::string name;
  robots::Geometry geometry;  // for compound objects, the bounding box of the parts
  double mass_kg = 0.0;
  Eigen::Isometry3d world_T_object = Eigen::Isometry3d::Identity();
  bool present = true;  // false once a perturbation took it away
};

class GroundTruth {
 public:
  virtual ~GroundTruth() = default;
  virtual Eigen::Isometry3d world_T_base() const = 0;
  virtual std::vector<ObjectTruth> Objects() const = 0;
  virtual ObjectTruth Object(const std::string& name) const = 0;  // throws std::out_of_range
  // The scenario's goal and the relations that hold now, over its task-relevant pairs.
  virtual std::vector<Triplet> Goal() const = 0;
  virtual std::vector<Triplet> Relations() const = 0;
  // Whether the arm at joints q (rad) collides with anything but the objects named in
  // `ignore` (e.g. the one being grasped). For motion planning.
  virtual bool ArmCollisionFree(const Eigen::Matrix<double, 7, 1>& q, const std::vector<std::string>& ignore) const = 0;
};

}  // namespace tts::controllers
