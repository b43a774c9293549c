#pragma once
// A servo-rate joint reference that follows a (possibly jumping) goal within velocity,
// acceleration and jerk limits, so a motion generator never sees a discontinuity: what a
// Franka's 1 kHz loop needs between the controller's 15 Hz targets. Per joint and per tick:
// the wanted velocity brakes to stop at the goal (as a trajectory with a reduced braking
// deceleration, leaving room for the jerk-limited ramp), the wanted acceleration ramps down
// to reach that velocity without overshoot (the same rule one level up), and the acceleration
// moves toward it by at most jerk·dt. |v| <= v_max and |a| <= a_max hold exactly, and
// |Δa| <= j_max·dt as long as the velocity cap does not cut (the plan keeps it from doing so).

#include "robots/robot_backend.h"

namespace tts::robots {

struct JointLimits {
  Vector7d max_velocity;      // rad/s
  Vector7d max_acceleration;  // rad/s²
  Vector7d max_jerk;          // rad/s³
};

class JointLimiter {
 public:
  explicit JointLimiter(const JointLimits& limits) : limits_(limits) {}

  // Starts at rest at q (rad).
  void Reset(const Vector7d& q);
  // One tick of dt seconds toward goal; returns the new reference position.
  const Vector7d& Step(const Vector7d& goal, double dt);

  const Vector7d& q() const { return q_; }
  const Vector7d& dq() const { return dq_; }
  const Vector7d& ddq() const { return ddq_; }
  bool AtRest(const Vector7d& goal, double tolerance_rad = 1e-6) const;

 private:
  JointLimits limits_;
  Vector7d q_ = Vector7d::Zero();
  Vector7d dq_ = Vector7d::Zero();
  Vector7d ddq_ = Vector7d::Zero();
};

}  // namespace tts::robots
