#pragma once
// A robot as the rest of the project sees it: links, joints and shapes in plain structs,
// independent of the URDF parser and of Bullet. Lengths in metres, angles in radians,
// masses in kg, inertias in kg·m².

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

namespace tts::robots {

struct Geometry {
  enum class Type { kBox, kSphere, kCylinder, kCapsule, kMesh };
  Type type = Type::kBox;
  Eigen::Vector3d box_size_m = Eigen::Vector3d::Zero();  // full edge lengths (kBox)
  double radius_m = 0.0;                                 // kSphere, kCylinder, kCapsule
  double length_m = 0.0;  // kCylinder, kCapsule: along the shape's z; capsule: without caps
  std::string mesh_file;  // kMesh (not loaded by the Bullet builder yet)
  Eigen::Vector3d mesh_scale = Eigen::Vector3d::Ones();
};

// Volume of a primitive, m³ (0 for meshes).
double Volume(const Geometry& geometry);

struct Shape {
  Geometry geometry;
  Eigen::Isometry3d link_T_shape = Eigen::Isometry3d::Identity();
  Eigen::Vector4d rgba{0.8, 0.8, 0.8, 1.0};  // visuals only; from <material><color>
};

struct Inertial {
  double mass_kg = 0.0;
  Eigen::Isometry3d link_T_com = Eigen::Isometry3d::Identity();
  Eigen::Matrix3d inertia_com = Eigen::Matrix3d::Zero();  // about the COM, in link_T_com axes
};

struct Link {
  std::string name;
  Inertial inertial;
  std::vector<Shape> visuals;
  std::vector<Shape> collisions;
  int parent_joint = -1;  // index into RobotDescription::joints; -1 for the root
};

enum class JointType { kFixed, kRevolute, kContinuous, kPrismatic };

struct JointMimic {
  int joint = -1;  // the joint this one follows: q = multiplier * q_joint + offset
  double multiplier = 1.0;
  double offset = 0.0;
};

struct Joint {
  std::string name;
  JointType type = JointType::kFixed;
  int parent_link = -1;
  int child_link = -1;
  Eigen::Isometry3d parent_T_joint = Eigen::Isometry3d::Identity();  // joint frame at q = 0
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();                   // unit, in joint frame
  double lower = 0.0, upper = 0.0;                                   // rad or m; both 0 for fixed and continuous joints
  double max_velocity = 0.0;                                         // rad/s or m/s
  double max_effort = 0.0;                                           // N·m or N
  double damping = 0.0;
  double friction = 0.0;
  std::optional<JointMimic> mimic;

  bool movable() const { return type != JointType::kFixed; }
};

// Links are ordered so that every parent comes before its children; links[0] is the root.
// joints[i] is the joint whose child is links[j] for exactly one j.
struct RobotDescription {
  std::string name;
  std::string source;  // the file it was read from, for messages
  std::vector<Link> links;
  std::vector<Joint> joints;

  // Index of the link or joint with that name; throws std::out_of_range naming it otherwise.
  int LinkIndex(const std::string& link_name) const;
  int JointIndex(const std::string& joint_name) const;
};

}  // namespace tts::robots
