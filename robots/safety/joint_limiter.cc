#include "robots/safety/joint_limiter.h"

#include <algorithm>
#include <cmath>

namespace tts::robots {
namespace {

// The magnitude-limited signed value toward which `gap` is closed: min(cap, sqrt(2·rate·|gap|),
// |gap|/dt) with the sign of gap. Closing at the rate then lands on zero gap.
double Toward(double gap, double cap, double rate, double dt) {
  return std::copysign(std::min({cap, std::sqrt(2.0 * rate * std::abs(gap)), std::abs(gap) / dt}), gap);
}

}  // namespace

void JointLimiter::Reset(const Vector7d& q) {
  q_ = q;
  dq_.setZero();
  ddq_.setZero();
}

const Vector7d& JointLimiter::Step(const Vector7d& goal, double dt) {
  for (int i = 0; i < 7; ++i) {
    const double v_max = limits_.max_velocity[i];
    const double a_max = limits_.max_acceleration[i];
    const double j_max = limits_.max_jerk[i];
    // Braking at half the acceleration limit leaves time for the jerk-limited ramps.
    const double v_want = Toward(goal[i] - q_[i], v_max, 0.5 * a_max, dt);
    // Ramping the acceleration to zero at j gains a²/(2j); planned at half the jerk limit,
    // the wanted acceleration falls at j/2, which the ramp can follow in discrete ticks.
    const double a_want = Toward(v_want - dq_[i], a_max, 0.5 * j_max, dt);
    const double a = ddq_[i] + std::clamp(a_want - ddq_[i], -j_max * dt, j_max * dt);
    const double v = std::clamp(dq_[i] + a * dt, -v_max, v_max);
    ddq_[i] = (v - dq_[i]) / dt;  // what was applied, should the velocity cap have cut it
    dq_[i] = v;
    q_[i] += v * dt;
  }
  return q_;
}

bool JointLimiter::AtRest(const Vector7d& goal, double tolerance_rad) const {
  return (goal - q_).cwiseAbs().maxCoeff() <= tolerance_rad && dq_.cwiseAbs().maxCoeff() <= 1e-6;
}

}  // namespace tts::robots
