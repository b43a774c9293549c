#pragma once
// The serial chain of a RobotDescription between a base link and a tip link, with forward
// kinematics and the geometric Jacobian. Immutable after construction. The q-taking calls
// write into caller-owned storage and allocate nothing once it has the right size, so they
// can sit in a control loop or an IK iteration.
//
// Frames: `base_T_x` maps coordinates in frame x to the base link's frame. Lengths in m,
// revolute joint values in rad, prismatic joint values in m.

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "robots/robot_description.h"

namespace tts::robots {

// 6×n Jacobian: rows [linear (m per joint unit); angular (rad per joint unit)].
using Matrix6Xd = Eigen::Matrix<double, 6, Eigen::Dynamic>;

class KinematicChain final {
 public:
  // The path from `base_link` down to `tip_link`; `base_link` must be an ancestor of (or equal
  // to) `tip_link`. Movable joints on the path become the chain's n joints, ordered base to
  // tip; fixed joints are folded into constant transforms. Throws std::invalid_argument if
  // a name is unknown (listing the robot's links), if the base is not an ancestor of the tip,
  // or if a joint on the path mimics another (its value would not be free).
  KinematicChain(const RobotDescription& robot, const std::string& base_link, const std::string& tip_link);

  int num_joints() const { return static_cast<int>(segments_.size()); }
  const std::string& base_link() const { return base_link_; }
  const std::string& tip_link() const { return tip_link_; }
  // Names of the n movable joints, base to tip.
  const std::vector<std::string>& joint_names() const { return joint_names_; }

  // Per-joint limits from the description (rad, m; rad/s, m/s). Continuous joints have
  // lower = -inf and upper = +inf.
  const Eigen::VectorXd& lower_limits() const { return lower_; }
  const Eigen::VectorXd& upper_limits() const { return upper_; }
  const Eigen::VectorXd& max_velocities() const { return max_velocity_; }
  // Whether lower - tolerance <= q <= upper + tolerance for every joint.
  bool WithinLimits(const Eigen::Ref<const Eigen::VectorXd>& q, double tolerance = 0.0) const;

  // base_T_tip at q. Throws std::invalid_argument if q.size() != num_joints().
  Eigen::Isometry3d FK(const Eigen::Ref<const Eigen::VectorXd>& q) const;

  // base_T_joint of every movable joint at q, base to tip: the frame of the joint's child
  // link (for the Panda, panda_link1 … panda_link7). Resizes *base_T_joint to n.
  void JointFrames(const Eigen::Ref<const Eigen::VectorXd>& q, std::vector<Eigen::Isometry3d>* base_T_joint) const;

  // Geometric Jacobian of the tip point, in the base frame: the twist [v; ω] of the tip is
  // J · dq, with v the velocity of the tip frame's origin. Resizes *jacobian to 6×n.
  void Jacobian(const Eigen::Ref<const Eigen::VectorXd>& q, Matrix6Xd* jacobian) const;

  // FK and Jacobian from one pass over the chain (what an IK iteration needs).
  void FKAndJacobian(const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Isometry3d* base_T_tip,
                     Matrix6Xd* jacobian) const;

 private:
  struct Segment {
    // From the previous movable joint's child frame (or the base) to this joint's frame at
    // q = 0, fixed joints in between folded in.
    Eigen::Isometry3d prev_T_joint = Eigen::Isometry3d::Identity();
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // unit, in the joint frame
    bool prismatic = false;
    bool axis_is_z = true;  // the common case, rotated without building a matrix
  };

  void CheckSize(const Eigen::Ref<const Eigen::VectorXd>& q, const char* function) const;
  // Right-multiplies *t by segment i's fixed transform and its motion at value qi.
  void Advance(int i, double qi, Eigen::Isometry3d* t) const;

  std::string base_link_;
  std::string tip_link_;
  std::vector<std::string> joint_names_;
  std::vector<Segment> segments_;
  Eigen::Isometry3d last_T_tip_ = Eigen::Isometry3d::Identity();
  Eigen::VectorXd lower_;
  Eigen::VectorXd upper_;
  Eigen::VectorXd max_velocity_;
};

}  // namespace tts::robots
