#include "robots/kinematics/kinematic_chain.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace tts::robots {
namespace {

int FindLink(const RobotDescription& robot, const std::string& name, const char* role) {
  try {
    return robot.LinkIndex(name);
  } catch (const std::out_of_range& e) {
    // LinkIndex's message names the link and lists the robot's links.
    throw std::invalid_argument(std::string("KinematicChain: unknown ") + role + " link: " + e.what());
  }
}

}  // namespace

KinematicChain::KinematicChain(const RobotDescription& robot, const std::string& base_link, const std::string& tip_link)
    : base_link_(base_link), tip_link_(tip_link) {
  const int base = FindLink(robot, base_link, "base");
  const int tip = FindLink(robot, tip_link, "tip");

  // Walk up from the tip; parents come before children, so this ends at the root at worst.
  std::vector<int> path;
  for (int link = tip; link != base;) {
    const int joint = robot.links[link].parent_joint;
    if (joint < 0)
      throw std::invalid_argument("KinematicChain: base link '" + base_link + "' is not an ancestor of tip link '" +
                                  tip_link + "' in robot '" + robot.name + "' (going up from the tip ends at '" +
                                  robot.links[link].name + "')");
    path.push_back(joint);
    link = robot.joints[joint].parent_link;
  }
  std::reverse(path.begin(), path.end());

  Eigen::Isometry3d pending = Eigen::Isometry3d::Identity();
  std::vector<double> lower, upper, max_velocity;
  for (int index : path) {
    const Joint& joint = robot.joints[index];
    pending = pending * joint.parent_T_joint;
    if (!joint.movable()) continue;
    if (joint.mimic)
      throw std::invalid_argument("KinematicChain: joint '" + joint.name + "' on the path '" + base_link + "' -> '" +
                                  tip_link + "' mimics another joint; a chain needs independent joints");
    Segment segment;
    segment.prev_T_joint = pending;
    segment.axis = joint.axis.normalized();
    segment.prismatic = joint.type == JointType::kPrismatic;
    segment.axis_is_z = segment.axis == Eigen::Vector3d::UnitZ();
    segments_.push_back(segment);
    joint_names_.push_back(joint.name);
    const bool continuous = joint.type == JointType::kContinuous;
    lower.push_back(continuous ? -std::numeric_limits<double>::infinity() : joint.lower);
    upper.push_back(continuous ? std::numeric_limits<double>::infinity() : joint.upper);
    max_velocity.push_back(joint.max_velocity);
    pending = Eigen::Isometry3d::Identity();
  }
  last_T_tip_ = pending;
  const auto n = static_cast<Eigen::Index>(segments_.size());
  lower_ = Eigen::Map<const Eigen::VectorXd>(lower.data(), n);
  upper_ = Eigen::Map<const Eigen::VectorXd>(upper.data(), n);
  max_velocity_ = Eigen::Map<const Eigen::VectorXd>(max_velocity.data(), n);
}

bool KinematicChain::WithinLimits(const Eigen::Ref<const Eigen::VectorXd>& q, double tolerance) const {
  CheckSize(q, "WithinLimits");
  return ((q - lower_).array() >= -tolerance).all() && ((upper_ - q).array() >= -tolerance).all();
}

void KinematicChain::CheckSize(const Eigen::Ref<const Eigen::VectorXd>& q, const char* function) const {
  if (q.size() != num_joints())
    throw std::invalid_argument("KinematicChain::" + std::string(function) + ": q has " + std::to_string(q.size()) +
                                " values, expected " + std::to_string(num_joints()) + " (the joints from '" +
                                base_link_ + "' to '" + tip_link_ + "')");
}

void KinematicChain::Advance(int i, double qi, Eigen::Isometry3d* t) const {
  const Segment& segment = segments_[static_cast<size_t>(i)];
  *t = *t * segment.prev_T_joint;
  if (segment.prismatic) {
    t->translation() += qi * (t->linear() * segment.axis);
  } else if (segment.axis_is_z) {
    // R · Rz(qi), column by column.
    const double c = std::cos(qi), s = std::sin(qi);
    const Eigen::Vector3d x = t->linear().col(0);
    const Eigen::Vector3d y = t->linear().col(1);
    t->linear().col(0) = c * x + s * y;
    t->linear().col(1) = c * y - s * x;
  } else {
    t->linear() = t->linear() * Eigen::AngleAxisd(qi, segment.axis).toRotationMatrix();
  }
}

Eigen::Isometry3d KinematicChain::FK(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  CheckSize(q, "FK");
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int i = 0; i < num_joints(); ++i) Advance(i, q[i], &t);
  return t * last_T_tip_;
}

void KinematicChain::JointFrames(const Eigen::Ref<const Eigen::VectorXd>& q,
                                 std::vector<Eigen::Isometry3d>* base_T_joint) const {
  CheckSize(q, "JointFrames");
  base_T_joint->resize(segments_.size());
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int i = 0; i < num_joints(); ++i) {
    Advance(i, q[i], &t);
    (*base_T_joint)[static_cast<size_t>(i)] = t;
  }
}

void KinematicChain::Jacobian(const Eigen::Ref<const Eigen::VectorXd>& q, Matrix6Xd* jacobian) const {
  Eigen::Isometry3d base_T_tip;
  FKAndJacobian(q, &base_T_tip, jacobian);
}

void KinematicChain::FKAndJacobian(const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Isometry3d* base_T_tip,
                                   Matrix6Xd* jacobian) const {
  CheckSize(q, "FKAndJacobian");
  if (jacobian->cols() != num_joints()) jacobian->resize(6, num_joints());
  // First pass fills each column with the joint's origin (top) and axis (bottom) in the
  // base frame; the tip position is known only at the end.
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int i = 0; i < num_joints(); ++i) {
    Advance(i, q[i], &t);
    const Segment& segment = segments_[static_cast<size_t>(i)];
    jacobian->col(i).head<3>() = t.translation();
    jacobian->col(i).tail<3>() = segment.axis_is_z ? Eigen::Vector3d(t.linear().col(2)) : t.linear() * segment.axis;
  }
  *base_T_tip = t * last_T_tip_;
  const Eigen::Vector3d tip = base_T_tip->translation();
  for (int i = 0; i < num_joints(); ++i) {
    const Eigen::Vector3d axis = jacobian->col(i).tail<3>();
    if (segments_[static_cast<size_t>(i)].prismatic) {
      jacobian->col(i).head<3>() = axis;
      jacobian->col(i).tail<3>().setZero();
    } else {
      jacobian->col(i).head<3>() = axis.cross(tip - jacobian->col(i).head<3>());
    }
  }
}

}  // namespace tts::robots
