#pragma once
// One tick of a one-dimensional trajectory toward a goal within a speed and an acceleration
// limit: it accelerates, cruises and brakes so as to stop at the goal. The arm's joints and
// the gripper's fingers both follow their targets this way.

#include <algorithm>
#include <cmath>

namespace tts::robots {

// Advances position *q and velocity *v by dt toward `goal` with |v| <= v_max, |a| <= a_max.
inline void TrackStep(double goal, double v_max, double a_max, double dt, double* q, double* v) {
  const double e = goal - *q;
  const double stop_speed = std::sqrt(2.0 * a_max * std::abs(e));
  const double v_des = std::copysign(std::min({v_max, stop_speed, std::abs(e) / dt}), e);
  *v += std::clamp(v_des - *v, -a_max * dt, a_max * dt);
  *q += *v * dt;
}

}  // namespace tts::robots
