// The servo-rate joint limiter: from steps, reversals and random goal jumps, the reference
// never exceeds the velocity, acceleration and jerk limits (by finite differences of what it
// outputs) and settles at the goal without a large overshoot.

#include "robots/safety/joint_limiter.h"

#include <random>

#include <gtest/gtest.h>

#include "robots/safety/safety_limits.h"

namespace tts::robots {
namespace {

constexpr double kDt = 0.001;  // a Franka's 1 kHz

JointLimits PandaLimits() {
  const SafetyLimits s = PandaSafetyLimits();
  return {s.max_velocity, s.max_acceleration, s.max_jerk};
}

// Runs the limiter and checks the limits on finite differences of its positions.
struct Checked {
  JointLimits limits = PandaLimits();
  JointLimiter limiter{limits};
  Vector7d q_prev, v_prev = Vector7d::Zero(), a_prev = Vector7d::Zero();
  Vector7d peak_v = Vector7d::Zero(), peak_a = Vector7d::Zero(), peak_j = Vector7d::Zero();

  explicit Checked(const Vector7d& q0) : q_prev(q0) { limiter.Reset(q0); }
  void Step(const Vector7d& goal) {
    const Vector7d q = limiter.Step(goal, kDt);
    const Vector7d v = (q - q_prev) / kDt;
    const Vector7d a = (v - v_prev) / kDt;
    const Vector7d j = (a - a_prev) / kDt;
    peak_v = peak_v.cwiseMax(v.cwiseAbs());
    peak_a = peak_a.cwiseMax(a.cwiseAbs());
    peak_j = peak_j.cwiseMax(j.cwiseAbs());
    q_prev = q;
    v_prev = v;
    a_prev = a;
  }
  void ExpectWithinLimits() const {
    for (int i = 0; i < 7; ++i) {
      EXPECT_LE(peak_v[i], limits.max_velocity[i] * (1 + 1e-9)) << "joint " << i;
      EXPECT_LE(peak_a[i], limits.max_acceleration[i] * (1 + 1e-6)) << "joint " << i;
      EXPECT_LE(peak_j[i], limits.max_jerk[i] * (1 + 1e-6)) << "joint " << i;
    }
  }
};

TEST(JointLimiter, AStepGoalIsReachedWithinTheLimits) {
  const Vector7d start = Vector7d::Zero();
  Checked c(start);
  const Vector7d goal = (Vector7d() << 1.5, -1.0, 2.0, -1.2, 0.8, 2.5, -2.0).finished();
  Vector7d overshoot = Vector7d::Zero();
  for (int k = 0; k < 5000; ++k) {
    c.Step(goal);
    overshoot = overshoot.cwiseMax(((c.limiter.q() - goal).array() * (goal - start).array().sign()).matrix());
  }
  c.ExpectWithinLimits();
  EXPECT_LT((c.limiter.q() - goal).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT(overshoot.maxCoeff(), 1e-3);
  // It uses the limits rather than crawling: the far joints reach full speed.
  EXPECT_GT(c.peak_v[2], 0.99 * c.limits.max_velocity[2]);
}

TEST(JointLimiter, AReversalMidMotionStaysWithinTheLimits) {
  Checked c(Vector7d::Zero());
  const Vector7d far = Vector7d::Constant(1.0);
  for (int k = 0; k < 300; ++k) c.Step(far);
  ASSERT_GT(c.limiter.dq().minCoeff(), 0.5);  // moving fast toward +1
  for (int k = 0; k < 4000; ++k) c.Step(-far);
  c.ExpectWithinLimits();
  EXPECT_LT((c.limiter.q() + far).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(JointLimiter, RandomGoalJumpsAt15HzStayWithinTheLimits) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> jump(-0.4, 0.4);
  Checked c(Vector7d::Zero());
  Vector7d goal = Vector7d::Zero();
  for (int k = 0; k < 20000; ++k) {
    if (k % 67 == 0)
      for (int i = 0; i < 7; ++i) goal[i] += jump(rng);
    c.Step(goal);
  }
  c.ExpectWithinLimits();
}

TEST(JointLimiter, AGoalAtTheStartIsAtRest) {
  const Vector7d q0 = (Vector7d() << 0.1, 0.2, 0.3, -1.0, 0.5, 1.0, 0.0).finished();
  JointLimiter l(PandaLimits());
  l.Reset(q0);
  for (int k = 0; k < 10; ++k) l.Step(q0, kDt);
  EXPECT_TRUE(l.AtRest(q0));
  EXPECT_EQ(l.q(), q0);
}

}  // namespace
}  // namespace tts::robots
