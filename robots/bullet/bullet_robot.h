#pragma once
// A RobotDescription built as a btMultiBody in a Bullet world: one Bullet link per URDF link
// (fixed joints included, so every URDF link keeps a pose), joint limits enforced by limit
// constraints, one motor per movable joint, <mimic> joints coupled by gear constraints.
// Owns every Bullet object it adds and removes them from the world on destruction.

#include <memory>
#include <vector>

#include <Eigen/Geometry>

#include "robots/robot_description.h"

class btMultiBodyDynamicsWorld;
class btMultiBodyLinkCollider;

namespace tts::robots {

struct BulletRobotOptions {
  Eigen::Isometry3d world_T_base = Eigen::Isometry3d::Identity();
  double time_step_s = 1.0 / 240;  // the world's fixed physics step: efforts become impulses
  // URDF links without mass (frames such as a flange or a TCP) get this mass and a matching
  // small inertia: Featherstone's articulated-body algorithm needs positive masses.
  double frame_link_mass_kg = 1e-3;
  // Gear constraints of mimic joints: error reduction and maximal force (N or N·m).
  double mimic_erp = 0.2;
  double mimic_max_force = 500.0;
  int collision_group = 2;
  int collision_mask = -1;
};

class BulletRobot {
 public:
  // Adds the robot to `world`, at rest at q = 0 (clamped into the limits).
  // Throws std::invalid_argument if the description cannot be built (names the link/joint).
  BulletRobot(const RobotDescription& robot, btMultiBodyDynamicsWorld* world, const BulletRobotOptions& options = {});
  ~BulletRobot();
  BulletRobot(const BulletRobot&) = delete;
  BulletRobot& operator=(const BulletRobot&) = delete;

  const RobotDescription& description() const { return robot_; }

  // Joint indices are RobotDescription::joints indices; fixed joints read 0.
  double JointPosition(int joint) const;
  double JointVelocity(int joint) const;
  // Puts a joint at a position with zero velocity, outside the dynamics (initial states).
  void ResetJoint(int joint, double position);

  // Motor of a movable joint, per physics step: drive toward position with velocity
  // feed-forward, `kp` and `kd` being Bullet's motor gains (kp = 0: pure velocity control),
  // within ±max_effort (N·m or N).
  void SetMotor(int joint, double position, double velocity, double kp, double kd, double max_effort);
  void DisableMotor(int joint);

  // Pose of a URDF link frame (not its centre of mass) in the world, as of the last
  // RefreshPoses(); the world calls it after every step and ResetJoint calls it too.
  Eigen::Isometry3d LinkPose(int link) const;
  void RefreshPoses();

  // The collision object of a link (nullptr if the link has no collision geometry and does not
  // move: a moving link without geometry has an empty one, so that its motor is solved). For
  // the world that holds the robot (harness/world); nothing else sees Bullet's objects.
  btMultiBodyLinkCollider* Collider(int link) const;

 private:
  struct Impl;
  RobotDescription robot_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tts::robots
