#pragma once
// The Panda as the expert plans with it: the chain panda_link0 -> panda_tcp of the robot's URDF,
// its joint limits and the inverse kinematics the sim backend also uses, so that a TCP target
// the expert emits lands on the joint configuration it planned. Frames: base = panda_link0.

#include <cstdint>
#include <optional>
#include <string>

#include <Eigen/Geometry>

#include "robots/kinematics/inverse_kinematics.h"
#include "robots/robot_backend.h"

namespace tts::controllers::expert {

using robots::Vector7d;

class ArmModel final {
 public:
  // `urdf_path` relative to the data root ($TTS_DATA_DIR, else the source tree).
  explicit ArmModel(const std::string& urdf_path = "robots/franka_panda/panda.urdf");

  const robots::KinematicChain& chain() const { return ik_.chain(); }
  Vector7d lower() const { return chain().lower_limits(); }
  Vector7d upper() const { return chain().upper_limits(); }
  Vector7d max_velocity() const { return chain().max_velocities(); }
  // Panda joint acceleration limits (rad/s²): Franka's published joint limits (the
  // control-parameters documentation of libfranka).
  static Vector7d MaxAcceleration();

  Eigen::Isometry3d FK(const Vector7d& q) const { return chain().FK(q); }
  // A configuration putting the TCP at base_T_tcp, near q_seed; nullopt if none converged.
  std::optional<Vector7d> Solve(const Eigen::Isometry3d& base_T_tcp, const Vector7d& q_seed,
                                std::uint64_t seed = 0) const;

 private:
  robots::InverseKinematics ik_;
};

// The TCP pointing straight down (TCP z = world -z) with its fingers closing along the world
// direction (-sin yaw, cos yaw, 0), at `position` (world frame): the grasp of pick_demo.
Eigen::Isometry3d TopDownPose(const Eigen::Vector3d& position, double yaw_rad);
// The yaw of a top-down TCP orientation (inverse of TopDownPose's rotation).
double TopDownYaw(const Eigen::Matrix3d& world_R_tcp);
// `angle` wrapped into (-pi, pi].
double WrapAngle(double angle);

}  // namespace tts::controllers::expert
