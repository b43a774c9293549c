#include "controllers/expert/arm_model.h"

#include <cmath>
#include "common/config/data_path.h"
#include "robots/urdf_parser.h"

namespace tts::controllers::expert {
namespace {

robots::KinematicChain PandaChain(const std::string& urdf_path) {
  return robots::KinematicChain(robots::LoadUrdfFile(config::ResolveDataPath(urdf_path)), "panda_link0", "panda_tcp");
}

}  // namespace

ArmModel::ArmModel(const std::string& urdf_path) : ik_(PandaChain(urdf_path)) {}

Vector7d ArmModel::MaxAcceleration() { return (Vector7d() << 15, 7.5, 10, 12.5, 15, 20, 20).finished(); }

std::optional<Vector7d> ArmModel::Solve(const Eigen::Isometry3d& base_T_tcp, const Vector7d& q_seed,
                                        std::uint64_t seed) const {
  const robots::IkResult r = ik_.Solve(base_T_tcp, Eigen::VectorXd(q_seed), seed);
  if (!r.success) return std::nullopt;
  return Vector7d(r.q);
}

Eigen::Isometry3d TopDownPose(const Eigen::Vector3d& position, double yaw_rad) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() =
      (Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  pose.translation() = position;
  return pose;
}

double TopDownYaw(const Eigen::Matrix3d& world_R_tcp) { return std::atan2(world_R_tcp(1, 0), world_R_tcp(0, 0)); }

double WrapAngle(double angle) {
  angle = std::fmod(angle + M_PI, 2 * M_PI);
  if (angle <= 0) angle += 2 * M_PI;
  return angle - M_PI;
}

}  // namespace tts::controllers::expert
