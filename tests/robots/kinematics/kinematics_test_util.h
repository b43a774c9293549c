#pragma once
// Shared by the kinematics tests and benchmarks/kinematics_bench.cc: the Panda model, an
// independent modified-DH forward kinematics from Franka's published DH table (libfranka's
// control-parameters documentation), and the table-top target set.

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "common/config/data_path.h"
#include "robots/kinematics/kinematic_chain.h"
#include "robots/robot_description.h"
#include "robots/urdf_parser.h"

namespace tts::robots::kinematics_test {

constexpr double kPi = 3.14159265358979323846;

inline std::string DataDir() { return config::DataRoot(); }

inline const RobotDescription& Panda() {
  static const RobotDescription robot = LoadUrdfFile(DataDir() + "/robots/franka_panda/panda.urdf");
  return robot;
}

// One modified (Craig) DH step: RotX(alpha) · TransX(a) · RotZ(theta) · TransZ(d), written out.
inline Eigen::Isometry3d DhStep(double a, double d, double alpha, double theta) {
  const double ct = std::cos(theta), st = std::sin(theta);
  const double ca = std::cos(alpha), sa = std::sin(alpha);
  Eigen::Matrix4d m;
  // clang-format off
  m << ct, -st, 0, a,
       st * ca, ct * ca, -sa, -d * sa,
       st * sa, ct * sa, ca, d * ca,
       0, 0, 0, 1;
  // clang-format on
  return Eigen::Isometry3d(m);
}

// base_T_flange of the Panda from Franka's modified (Craig) DH table, θ_i = q_i (libfranka's
// control-parameters documentation; the franka_description URDF's joint origins agree).
inline Eigen::Isometry3d DhFlange(const Eigen::VectorXd& q) {
  static constexpr double kA[7] = {0, 0, 0, 0.0825, -0.0825, 0, 0.088};
  static constexpr double kD[7] = {0.333, 0, 0.316, 0, 0.384, 0, 0};
  static constexpr double kAlpha[7] = {0, -kPi / 2, kPi / 2, kPi / 2, -kPi / 2, kPi / 2, kPi / 2};
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 7; ++i) t = t * DhStep(kA[i], kD[i], kAlpha[i], q[i]);
  return t * DhStep(0, 0.107, 0, 0);
}

// The TCP from the flange: hand rotated −π/4 about z, TCP 0.1034 m along z.
inline Eigen::Isometry3d DhTcp(const Eigen::VectorXd& q) {
  return DhFlange(q) * Eigen::AngleAxisd(-kPi / 4, Eigen::Vector3d::UnitZ()) * Eigen::Translation3d(0, 0, 0.1034);
}

// Uniform within the chain's limits (all finite for the Panda).
inline Eigen::VectorXd RandomQ(const KinematicChain& chain, std::mt19937_64* rng) {
  Eigen::VectorXd q(chain.num_joints());
  for (int i = 0; i < q.size(); ++i) {
    const double u = static_cast<double>((*rng)() >> 11) * 0x1.0p-53;
    q[i] = chain.lower_limits()[i] + u * (chain.upper_limits()[i] - chain.lower_limits()[i]);
  }
  return q;
}

// A reachable table-top pose: the TCP of a configuration drawn uniformly within the joint
// limits, kept when the TCP lies in the box in front of the robot and above the table
// (base frame, m): 0.2 <= x <= 0.8, |y| <= 0.5, 0.02 <= z <= 0.6. The orientation is
// whatever that configuration gives.
struct Target {
  Eigen::VectorXd q;  // a configuration that reaches it
  Eigen::Isometry3d base_T_tcp;
};

inline bool InTableTopBox(const Eigen::Vector3d& p) {
  return p.x() >= 0.2 && p.x() <= 0.8 && std::abs(p.y()) <= 0.5 && p.z() >= 0.02 && p.z() <= 0.6;
}

inline std::vector<Target> TableTopTargets(const KinematicChain& panda_tcp, int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Target> targets;
  while (static_cast<int>(targets.size()) < count) {
    Target t{RandomQ(panda_tcp, &rng), {}};
    t.base_T_tcp = panda_tcp.FK(t.q);
    if (InTableTopBox(t.base_T_tcp.translation())) targets.push_back(t);
  }
  return targets;
}

// Angle of a · bᵀ (rad).
inline double RotationDistance(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a * b.transpose()).angle();
}

}  // namespace tts::robots::kinematics_test
