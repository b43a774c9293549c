#include "robots/bullet/bullet_robot.h"

#include <algorithm>
#include <stdexcept>

#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyGearConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <Eigen/Eigenvalues>

#include "robots/bullet/collision_shapes.h"
#include "robots/bullet/eigen_bullet.h"

namespace tts::robots {
namespace {

// Bullet's link frame is the link's principal inertial frame.
struct InertialFrame {
  Eigen::Isometry3d link_T_inertial = Eigen::Isometry3d::Identity();
  double mass = 0;
  Eigen::Vector3d principal_inertia = Eigen::Vector3d::Zero();
};

InertialFrame PrincipalFrame(const Link& link, double frame_link_mass) {
  InertialFrame f;
  f.link_T_inertial = link.inertial.link_T_com;
  if (link.inertial.mass_kg <= 0) {
    f.mass = frame_link_mass;
    f.principal_inertia.setConstant(frame_link_mass * 1e-4);  // a 1 cm radius of gyration
    return f;
  }
  f.mass = link.inertial.mass_kg;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(link.inertial.inertia_com);
  Eigen::Matrix3d axes = eig.eigenvectors();
  if (axes.determinant() < 0) axes.col(2) *= -1;
  f.link_T_inertial.linear() = link.inertial.link_T_com.linear() * axes;
  // Bullet wants a strictly positive inertia; a URDF may give zeros for point masses.
  f.principal_inertia = eig.eigenvalues().cwiseMax(f.mass * 1e-6);
  return f;
}

}  // namespace

struct BulletRobot::Impl {
  btMultiBodyDynamicsWorld* world = nullptr;
  BulletRobotOptions options;
  std::unique_ptr<btMultiBody> body;
  ShapeStore shapes;
  std::vector<InertialFrame> frames;                                // per description link
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;  // per link, may be null
  std::vector<std::unique_ptr<btMultiBodyJointMotor>> motors;       // per joint, may be null
  std::vector<std::unique_ptr<btMultiBodyConstraint>> constraints;  // limits, gears
  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_m;

  int BulletLink(const RobotDescription& robot, int joint) const { return robot.joints[joint].child_link - 1; }
};

BulletRobot::BulletRobot(const RobotDescription& robot, btMultiBodyDynamicsWorld* world,
                         const BulletRobotOptions& options)
    : robot_(robot), impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.world = world;
  m.options = options;
  const int n_links = static_cast<int>(robot_.links.size());
  if (n_links == 0) throw std::invalid_argument(robot_.source + ": the robot has no links");
  for (const Link& link : robot_.links) m.frames.push_back(PrincipalFrame(link, options.frame_link_mass_kg));

  const InertialFrame& root = m.frames[0];
  m.body = std::make_unique<btMultiBody>(n_links - 1, root.mass, ToBt(root.principal_inertia),
                                         /*fixedBase=*/true, /*canSleep=*/false);
  m.body->setBaseWorldTransform(ToBt(options.world_T_base * root.link_T_inertial));

  for (int l = 1; l < n_links; ++l) {
    const Joint& joint = robot_.joints[robot_.links[l].parent_joint];
    const InertialFrame& child = m.frames[l];
    const InertialFrame& parent = m.frames[joint.parent_link];
    const btTransform offset_in_a = ToBt(parent.link_T_inertial.inverse() * joint.parent_T_joint);
    const btTransform offset_in_b = ToBt(child.link_T_inertial.inverse());
    const btQuaternion rot_parent_to_this = offset_in_b.getRotation() * offset_in_a.inverse().getRotation();
    const btVector3 axis = quatRotate(offset_in_b.getRotation(), ToBt(joint.axis));
    const int parent_index = joint.parent_link - 1;
    const btVector3 inertia = ToBt(child.principal_inertia);
    switch (joint.type) {
      case JointType::kRevolute:
      case JointType::kContinuous:
        m.body->setupRevolute(l - 1, child.mass, inertia, parent_index, rot_parent_to_this, axis,
                              offset_in_a.getOrigin(), -offset_in_b.getOrigin(),
                              /*disableParentCollision=*/true);
        break;
      case JointType::kPrismatic:
        m.body->setupPrismatic(l - 1, child.mass, inertia, parent_index, rot_parent_to_this, axis,
                               offset_in_a.getOrigin(), -offset_in_b.getOrigin(),
                               /*disableParentCollision=*/true);
        break;
      case JointType::kFixed:
        m.body->setupFixed(l - 1, child.mass, inertia, parent_index, rot_parent_to_this, offset_in_a.getOrigin(),
                           -offset_in_b.getOrigin());
        break;
    }
  }
  m.body->finalizeMultiDof();
  m.body->setLinearDamping(0);
  m.body->setAngularDamping(0);
  m.body->setHasSelfCollision(false);
  world->addMultiBody(m.body.get(), options.collision_group, options.collision_mask);

  // Colliders: the compound sits in the Bullet (inertial) frame of the link. A link on a
  // movable joint without collision geometry (a virtual joint's frame, as in the human hand)
  // gets an empty compound, as pybullet gives it: Bullet solves a joint motor in the
  // simulation island of its link's collider, and a motor on a link without one is never
  // solved (the link falls freely).
  m.colliders.resize(n_links);
  for (int l = 0; l < n_links; ++l) {
    const Link& link = robot_.links[l];
    const bool moves = l > 0 && robot_.joints[link.parent_joint].movable();
    if (link.collisions.empty() && !moves) continue;
    btCompoundShape* compound;
    try {
      compound = m.shapes.MakeCompound(link.collisions, m.frames[l].link_T_inertial.inverse());
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(robot_.source + ": link '" + link.name + "': " + e.what());
    }
    auto collider = std::make_unique<btMultiBodyLinkCollider>(m.body.get(), l - 1);
    collider->setCollisionShape(compound);
    world->addCollisionObject(collider.get(), options.collision_group, options.collision_mask);
    if (l == 0)
      m.body->setBaseCollider(collider.get());
    else
      m.body->getLink(l - 1).m_collider = collider.get();
    m.colliders[l] = std::move(collider);
  }

  // Limits, motors (idle until SetMotor), mimic gears.
  m.motors.resize(robot_.joints.size());
  for (size_t j = 0; j < robot_.joints.size(); ++j) {
    const Joint& joint = robot_.joints[j];
    if (!joint.movable()) continue;
    const int bl = m.BulletLink(robot_, static_cast<int>(j));
    if (joint.type != JointType::kContinuous) {
      auto limit = std::make_unique<btMultiBodyJointLimitConstraint>(m.body.get(), bl, joint.lower, joint.upper);
      world->addMultiBodyConstraint(limit.get());
      m.constraints.push_back(std::move(limit));
    }
    if (joint.mimic) {
      const int leader = m.BulletLink(robot_, joint.mimic->joint);
      const btMatrix3x3 identity = btMatrix3x3::getIdentity();
      auto gear = std::make_unique<btMultiBodyGearConstraint>(
          m.body.get(), bl, m.body.get(), leader, btVector3(0, 0, 0), btVector3(0, 0, 0), identity, identity);
      // Bullet's gear row holds q_this + ratio · q_leader at the relative target.
      gear->setGearRatio(-joint.mimic->multiplier);
      gear->setRelativePositionTarget(joint.mimic->offset);
      gear->setErp(options.mimic_erp);
      gear->setMaxAppliedImpulse(options.mimic_max_force * options.time_step_s);
      world->addMultiBodyConstraint(gear.get());
      m.constraints.push_back(std::move(gear));
      continue;  // a mimic joint is driven through its leader
    }
    auto motor = std::make_unique<btMultiBodyJointMotor>(m.body.get(), bl, 0.0, 0.0);
    world->addMultiBodyConstraint(motor.get());
    m.motors[j] = std::move(motor);
  }

  for (size_t j = 0; j < robot_.joints.size(); ++j)
    if (robot_.joints[j].movable()) ResetJoint(static_cast<int>(j), 0.0);
}

BulletRobot::~BulletRobot() {
  Impl& m = *impl_;
  for (auto& motor : m.motors)
    if (motor) m.world->removeMultiBodyConstraint(motor.get());
  for (auto& c : m.constraints) m.world->removeMultiBodyConstraint(c.get());
  for (auto& c : m.colliders)
    if (c) m.world->removeCollisionObject(c.get());
  m.world->removeMultiBody(m.body.get());
}

double BulletRobot::JointPosition(int joint) const {
  const Joint& j = robot_.joints.at(joint);
  if (!j.movable()) return 0.0;
  return impl_->body->getJointPos(impl_->BulletLink(robot_, joint));
}

double BulletRobot::JointVelocity(int joint) const {
  const Joint& j = robot_.joints.at(joint);
  if (!j.movable()) return 0.0;
  return impl_->body->getJointVel(impl_->BulletLink(robot_, joint));
}

void BulletRobot::ResetJoint(int joint, double position) {
  const Joint& j = robot_.joints.at(joint);
  if (!j.movable()) return;
  if (j.type != JointType::kContinuous) position = std::clamp(position, j.lower, j.upper);
  const int bl = impl_->BulletLink(robot_, joint);
  impl_->body->setJointPos(bl, position);
  impl_->body->setJointVel(bl, 0.0);
  // Followers of a mimic joint move with it.
  for (size_t k = 0; k < robot_.joints.size(); ++k) {
    const Joint& f = robot_.joints[k];
    if (f.mimic && f.mimic->joint == joint)
      ResetJoint(static_cast<int>(k), f.mimic->multiplier * position + f.mimic->offset);
  }
  RefreshPoses();
}

void BulletRobot::SetMotor(int joint, double position, double velocity, double kp, double kd, double max_effort) {
  btMultiBodyJointMotor* motor = impl_->motors.at(joint).get();
  if (!motor)
    throw std::invalid_argument("joint '" + robot_.joints[joint].name +
                                "' has no motor (fixed, or a mimic joint driven by its leader)");
  motor->setPositionTarget(position, kp);
  motor->setVelocityTarget(velocity, kd);
  motor->setMaxAppliedImpulse(max_effort * impl_->options.time_step_s);
}

void BulletRobot::DisableMotor(int joint) {
  if (btMultiBodyJointMotor* motor = impl_->motors.at(joint).get()) motor->setMaxAppliedImpulse(0);
}

void BulletRobot::RefreshPoses() {
  Impl& m = *impl_;
  m.body->forwardKinematics(m.scratch_q, m.scratch_m);
  m.body->updateCollisionObjectWorldTransforms(m.scratch_q, m.scratch_m);
}

Eigen::Isometry3d BulletRobot::LinkPose(int link) const {
  const Impl& m = *impl_;
  const btTransform world_T_inertial =
      link == 0 ? m.body->getBaseWorldTransform() : m.body->getLink(link - 1).m_cachedWorldTransform;
  return ToEigen(world_T_inertial) * m.frames.at(link).link_T_inertial.inverse();
}

btMultiBodyLinkCollider* BulletRobot::Collider(int link) const { return impl_->colliders.at(link).get(); }


}  // namespace tts::robots
