#pragma once
// Inverse kinematics for a full tip pose (position and orientation) of a KinematicChain:
// damped least squares with error-adaptive (Levenberg–Marquardt) damping, joints clamped at
// their limits (a clamped joint leaves the solve for that iteration and the others take over
// its share of the task), and redundancy resolved toward a rest posture through the nullspace.
// An attempt starts from the caller's seed; if it fails, restarts start from joint values
// drawn uniformly within the limits by a std::mt19937_64 seeded by the caller, so the same
// call gives the same answer. Not converging is a result (success = false), not an exception.

#include <cstdint>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "robots/kinematics/kinematic_chain.h"

namespace tts::robots {

// The Franka Panda's ready pose, rad: [0, -π/4, 0, -3π/4, 0, π/2, π/4].
Eigen::VectorXd PandaReadyPose();

struct IkOptions {
  // Converged when both errors are below these. Well inside 1 mm / 0.01 rad; the last
  // iterations converge quadratically, so tight values cost about one iteration.
  double position_tolerance_m = 1e-5;
  double orientation_tolerance_rad = 1e-4;
  int max_iterations = 100;  // per attempt
  int max_restarts = 30;     // extra attempts from random seeds after the first one fails
  // An attempt gives up early when its error has not dropped by 1% in this many iterations.
  int stall_iterations = 10;

  // Damping λ² = min_damping² + error_damping · |e|², e = [position error (m); rotation
  // error (rad)]: strong far from the target, where a step near a singularity could be long
  // (it is at most |e|/(2λ) along any direction), vanishing at convergence.
  double min_damping = 1e-4;
  double error_damping = 0.1;

  // Largest change of any joint in one iteration (rad or m); longer steps are scaled down.
  double max_step = 0.4;
  // Per-iteration pull toward rest_q inside the nullspace of the task (fraction of the gap).
  double nullspace_gain = 0.1;
  // The rest posture; its size must be the chain's joint count. The default is the Panda's.
  Eigen::VectorXd rest_q = PandaReadyPose();
};

struct IkResult {
  bool success = false;
  Eigen::VectorXd q;                   // the solution, or the best attempt's end point; always within limits
  double position_error_m = 0.0;       // |p_target − p(q)|
  double orientation_error_rad = 0.0;  // angle of R_target · R(q)ᵀ
  int iterations = 0;                  // over all attempts
  int attempts = 0;                    // 1 + restarts used
};

class InverseKinematics final {
 public:
  // Throws std::invalid_argument if options do not fit the chain (rest_q size, limits,
  // non-positive tolerances or counts).
  explicit InverseKinematics(KinematicChain chain, IkOptions options = {});

  const KinematicChain& chain() const { return chain_; }
  const IkOptions& options() const { return options_; }

  // Joint values that put the tip at base_T_target. The first attempt starts at q_seed
  // (clamped to the limits); restarts draw from std::mt19937_64(seed). Throws
  // std::invalid_argument if q_seed.size() != chain().num_joints().
  IkResult Solve(const Eigen::Isometry3d& base_T_target, const Eigen::VectorXd& q_seed, std::uint64_t seed) const;
  // Same, seeded from the rest posture.
  IkResult Solve(const Eigen::Isometry3d& base_T_target, std::uint64_t seed) const {
    return Solve(base_T_target, options_.rest_q, seed);
  }

 private:
  KinematicChain chain_;
  IkOptions options_;
};

}  // namespace tts::robots
