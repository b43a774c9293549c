#include "robots/kinematics/inverse_kinematics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>

#include <Eigen/Cholesky>

namespace tts::robots {
namespace {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

constexpr double kPi = 3.14159265358979323846;
// Keeps JJᵀ invertible when clamping leaves fewer than six free joints (then no nullspace).
constexpr double kProjectionRegularization = 1e-10;

// Target minus current: position (m) and rotation vector of target · currentᵀ (rad), both
// in the base frame.
Vector6d PoseError(const Eigen::Isometry3d& base_T_target, const Eigen::Isometry3d& base_T_tip) {
  Vector6d e;
  e.head<3>() = base_T_target.translation() - base_T_tip.translation();
  const Eigen::AngleAxisd rotation(base_T_target.linear() * base_T_tip.linear().transpose());
  e.tail<3>() = rotation.angle() * rotation.axis();
  return e;
}

// A double in [0, 1) from the top 53 bits: the same on every standard library, which
// std::uniform_real_distribution does not promise.
double Uniform01(std::mt19937_64* rng) { return static_cast<double>((*rng)() >> 11) * 0x1.0p-53; }

// Per-solve scratch, so that iterations allocate nothing.
struct Workspace {
  explicit Workspace(int n) : jacobian(6, n), free_jacobian(6, n), q(n), dq(n), pull(n), free(n) {}
  Matrix6Xd jacobian;
  Matrix6Xd free_jacobian;  // the Jacobian with the clamped joints' columns zeroed
  Eigen::VectorXd q, dq, pull;
  Eigen::Array<bool, Eigen::Dynamic, 1> free;
};

struct Attempt {
  bool converged = false;
  double position_error_m = 0.0;
  double orientation_error_rad = 0.0;
  int iterations = 0;  // steps taken
  // Metres and radians weighted alike, to rank attempts and detect stalls.
  double Cost() const { return position_error_m + orientation_error_rad; }
};

class Solver {
 public:
  Solver(const KinematicChain& chain, const IkOptions& options, const Eigen::Isometry3d& target)
      : chain_(chain), options_(options), target_(target), ws_(chain.num_joints()) {}

  // Iterates from *q (within limits) and leaves the attempt's best point in *q.
  Attempt Run(Eigen::VectorXd* q) {
    Attempt best;
    double best_cost = std::numeric_limits<double>::infinity();
    double stall_reference = best_cost;
    int last_progress = 0;
    ws_.q = *q;
    Eigen::Isometry3d base_T_tip;
    int it = 0;
    for (;; ++it) {
      chain_.FKAndJacobian(ws_.q, &base_T_tip, &ws_.jacobian);
      const Vector6d e = PoseError(target_, base_T_tip);
      Attempt now;
      now.position_error_m = e.head<3>().norm();
      now.orientation_error_rad = e.tail<3>().norm();
      now.converged = now.position_error_m <= options_.position_tolerance_m &&
                      now.orientation_error_rad <= options_.orientation_tolerance_rad;
      if (now.converged || now.Cost() < best_cost) {
        best = now;
        best_cost = now.Cost();
        *q = ws_.q;
      }
      if (now.converged || it == options_.max_iterations) break;
      if (now.Cost() < 0.99 * stall_reference) {
        stall_reference = now.Cost();
        last_progress = it;
      } else if (it - last_progress >= options_.stall_iterations) {
        break;
      }
      Step(e);
      ws_.q += ws_.dq;
      // Only rounding can leave the limits here; Step keeps the step inside them.
      ws_.q = ws_.q.cwiseMax(chain_.lower_limits()).cwiseMin(chain_.upper_limits());
    }
    best.iterations = it;  // steps taken, whichever point was best
    return best;
  }

 private:
  // ws_.dq for task error e at ws_.q: damped least squares with joint clamping and a
  // nullspace pull toward the rest posture.
  void Step(const Vector6d& e) {
    const int n = chain_.num_joints();
    // Levenberg–Marquardt damping from the error (Sugihara 2011). The DLS step along a
    // singular direction is e·σ/(σ² + λ²) <= |e|/(2λ) = 1/(2·sqrt(error_damping)) whatever σ,
    // so near singularities the step stays bounded while the error is large, and the damping
    // vanishes as the error does, which keeps the last iterations quadratic.
    const double lambda_sq = options_.min_damping * options_.min_damping + options_.error_damping * e.squaredNorm();
    const Eigen::VectorXd& q = ws_.q;
    ws_.pull = options_.nullspace_gain * (options_.rest_q - q);
    ws_.free.setConstant(true);
    ws_.dq.setZero();
    Vector6d task = e;  // what the free joints must do: e minus the clamped joints' share
    // Each pass clamps the joints that would cross a limit and solves again without them.
    for (int pass = 0; pass <= n; ++pass) {
      ws_.free_jacobian = ws_.jacobian;
      for (int i = 0; i < n; ++i) {
        if (!ws_.free[i]) {
          ws_.free_jacobian.col(i).setZero();
          ws_.pull[i] = 0.0;
        }
      }
      const Matrix6d jjt = ws_.free_jacobian * ws_.free_jacobian.transpose();
      // The task through the damped pseudo-inverse J⁺ = Jᵀ(JJᵀ + λ²)⁻¹; the pull through an
      // (almost) undamped one, so that (I − J⁺J)·pull stays in the nullspace: with the
      // damped one it leaks into the task and holds the error above tolerance.
      const Vector6d task_weights = Eigen::LLT<Matrix6d>(jjt + lambda_sq * Matrix6d::Identity()).solve(task);
      const Vector6d pull_weights = Eigen::LLT<Matrix6d>(jjt + kProjectionRegularization * Matrix6d::Identity())
                                        .solve(ws_.free_jacobian * ws_.pull);
      bool clamped_more = false;
      for (int i = 0; i < n; ++i) {
        if (!ws_.free[i]) continue;
        ws_.dq[i] = ws_.pull[i] + ws_.free_jacobian.col(i).dot(task_weights - pull_weights);
        const double target = q[i] + ws_.dq[i];
        const double limit = target > chain_.upper_limits()[i]   ? chain_.upper_limits()[i]
                             : target < chain_.lower_limits()[i] ? chain_.lower_limits()[i]
                                                                 : target;
        if (limit != target) {
          ws_.free[i] = false;
          ws_.dq[i] = limit - q[i];
          task -= ws_.jacobian.col(i) * ws_.dq[i];
          clamped_more = true;
        }
      }
      if (!clamped_more) break;
    }
    const double largest = ws_.dq.cwiseAbs().maxCoeff();
    if (largest > options_.max_step) ws_.dq *= options_.max_step / largest;
  }

  const KinematicChain& chain_;
  const IkOptions& options_;
  const Eigen::Isometry3d& target_;
  Workspace ws_;
};

void Require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument("InverseKinematics: " + message);
}

}  // namespace

Eigen::VectorXd PandaReadyPose() {
  Eigen::VectorXd q(7);
  q << 0.0, -kPi / 4, 0.0, -3 * kPi / 4, 0.0, kPi / 2, kPi / 4;
  return q;
}

InverseKinematics::InverseKinematics(KinematicChain chain, IkOptions options)
    : chain_(std::move(chain)), options_(std::move(options)) {
  const int n = chain_.num_joints();
  Require(options_.rest_q.size() == n, "IkOptions::rest_q has " + std::to_string(options_.rest_q.size()) +
                                           " values, expected " + std::to_string(n) + " for the chain '" +
                                           chain_.base_link() + "' -> '" + chain_.tip_link() +
                                           "' (the default is the Panda's ready pose)");
  Require(options_.rest_q.allFinite(), "IkOptions::rest_q must be finite");
  Require(options_.position_tolerance_m > 0 && options_.orientation_tolerance_rad > 0, "tolerances must be positive");
  Require(options_.max_iterations > 0 && options_.max_restarts >= 0 && options_.stall_iterations > 0,
          "max_iterations and stall_iterations must be positive, max_restarts non-negative");
  Require(options_.min_damping >= 0 && options_.error_damping >= 0 && options_.nullspace_gain >= 0,
          "damping and nullspace gain must be non-negative");
  Require(options_.max_step > 0, "max_step must be positive");
  Require((chain_.lower_limits().array() <= chain_.upper_limits().array()).all(), "every joint needs lower <= upper");
}

IkResult InverseKinematics::Solve(const Eigen::Isometry3d& base_T_target, const Eigen::VectorXd& q_seed,
                                  std::uint64_t seed) const {
  const int n = chain_.num_joints();
  Require(q_seed.size() == n, "q_seed has " + std::to_string(q_seed.size()) + " values, expected " + std::to_string(n));
  const Eigen::VectorXd& lower = chain_.lower_limits();
  const Eigen::VectorXd& upper = chain_.upper_limits();

  Solver solver(chain_, options_, base_T_target);
  std::mt19937_64 rng(seed);
  IkResult result;
  Eigen::VectorXd q = q_seed.cwiseMax(lower).cwiseMin(upper);
  double best_cost = std::numeric_limits<double>::infinity();
  for (int attempt = 0; attempt <= options_.max_restarts; ++attempt) {
    if (attempt > 0) {
      for (int i = 0; i < n; ++i) {
        const double u = Uniform01(&rng);
        // Continuous joints (infinite limits) draw one turn around zero.
        q[i] = std::isfinite(lower[i]) && std::isfinite(upper[i]) ? lower[i] + u * (upper[i] - lower[i])
                                                                  : -kPi + u * 2 * kPi;
      }
    }
    const Attempt a = solver.Run(&q);
    result.iterations += a.iterations;
    result.attempts = attempt + 1;
    if (a.converged || a.Cost() < best_cost) {
      best_cost = a.Cost();
      result.success = a.converged;
      result.q = q;
      result.position_error_m = a.position_error_m;
      result.orientation_error_rad = a.orientation_error_rad;
    }
    if (a.converged) break;
  }
  return result;
}

}  // namespace tts::robots
