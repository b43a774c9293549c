#pragma once
// Geometry the expert derives from ground truth: world boxes of objects, top-down grasps and
// the footprint a held object needs. World frame throughout.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "controllers/ground_truth.h"

namespace tts::controllers::expert {

struct Box3 {
  Eigen::Vector3d min = Eigen::Vector3d::Zero(), max = Eigen::Vector3d::Zero();
  Eigen::Vector3d centre() const { return (min + max) / 2; }
  Eigen::Vector3d size() const { return max - min; }
};

// Axis-aligned world box of an object's geometry at its pose.
Box3 WorldBox(const ObjectTruth& object);

// A top-down grasp: TCP position and yaw (TopDownPose), the object's width across the pads.
struct Grasp {
  Eigen::Vector3d tcp_world = Eigen::Vector3d::Zero();
  double yaw_rad = 0.0;
  double width_m = 0.0;
  // TopDownPose's rotation at yaw_rad, tilted with the object when it does not stand upright
  // (a block in a tilted tray): the pads then meet its faces flat.
  Eigen::Matrix3d world_R_tcp = Eigen::Matrix3d::Identity();
  Eigen::Isometry3d Pose() const;
};
// Closes across the object's narrowest horizontal extent (a box's shorter side, a lying
// cylinder's diameter), at its centre height but keeping the fingertips off the table. The
// hand is symmetric, so the yaw is taken within pi/2 of `preferred_yaw_rad` (the expert passes
// the object's bearing from the base, which keeps the wrist near its rest posture); a
// footprint within 5 mm of square may be grasped either way and the nearer yaw is taken.
// nullopt if the object is wider than the open gripper in every horizontal direction.
std::optional<Grasp> TopDownGrasp(const ObjectTruth& object, double max_width_m = 0.075,
                                  double preferred_yaw_rad = 0.0);

// The object's horizontal principal axis (unit, world xy) and its extents along and across it.
struct Footprint {
  Eigen::Vector2d axis = Eigen::Vector2d::UnitX();
  double length_m = 0.0;  // along axis (the longer)
  double width_m = 0.0;   // across
};
Footprint HorizontalFootprint(const ObjectTruth& object);

const ObjectTruth* FindObject(const std::vector<ObjectTruth>& objects, const std::string& name);
bool HasTriplet(const std::vector<Triplet>& triplets, const Triplet& t);

}  // namespace tts::controllers::expert
