#include "controllers/tts/policy/waypoint_follower.h"

#include <algorithm>
#include <cmath>

namespace tts::policy {

void WaypointFollower::Reset(const robots::RobotState& robot) {
  closed_ = robot.gripper_width_m < options_.close_below_m;
  waiting_ = false;
  waited_s_ = 0;
  last_width_m_ = robot.gripper_width_m;
  still_steps_ = 0;
  hold_ = robot.base_T_tcp;
  commanded_.reset();
}

controllers::Action WaypointFollower::Step(const PolicyAction& waypoint, const robots::RobotState& robot) {
  const double dt = options_.control_period_s;
  controllers::Action action;
  action.gripper_width_m = held_opening();
  const double width_speed = std::abs(robot.gripper_width_m - last_width_m_) / dt;
  last_width_m_ = robot.gripper_width_m;
  if (waiting_) {
    waited_s_ += dt;
    still_steps_ = width_speed < options_.gripper_still_mps ? still_steps_ + 1 : 0;
    // Two still steps after the first (the command takes a step to reach the fingers).
    if ((still_steps_ >= 2 && waited_s_ > 2 * dt) || waited_s_ >= options_.gripper_wait_max_s) waiting_ = false;
    action.base_T_tcp_target = hold_;
    return action;
  }
  const Eigen::Vector3d tcp = robot.base_T_tcp.translation();
  const Eigen::Vector3d to_go = waypoint.base_T_tcp_target.translation() - tcp;
  // The path is stepped from the last commanded position, so that the arm's tracking lag does
  // not add up into the path; never more than lead_m ahead of the TCP as measured.
  Eigen::Vector3d from_p = tcp;
  if (options_.lead_m > 0 && commanded_) {
    const Eigen::Vector3d lead = *commanded_ - tcp;
    from_p = lead.norm() > options_.lead_m ? Eigen::Vector3d(tcp + lead.normalized() * options_.lead_m) : *commanded_;
  }
  const bool want_closed = waypoint.gripper_width_m < options_.close_below_m;
  if (want_closed != closed_ && to_go.norm() < options_.gripper_gate_m) {
    closed_ = want_closed;
    waiting_ = true;
    waited_s_ = 0;
    still_steps_ = 0;
    hold_ = robot.base_T_tcp;
    commanded_ = hold_.translation();
    action.base_T_tcp_target = hold_;
    action.gripper_width_m = held_opening();
    return action;
  }
  const double step = options_.max_speed_mps * dt;
  const Eigen::Vector3d path = waypoint.base_T_tcp_target.translation() - from_p;
  const Eigen::Vector3d move = path.norm() > step ? Eigen::Vector3d(path.normalized() * step) : path;
  const Eigen::Quaterniond from(robot.base_T_tcp.rotation()), to(waypoint.base_T_tcp_target.rotation());
  const double angle = from.angularDistance(to);
  const double turn = options_.max_turn_rps * dt;
  const Eigen::Quaterniond q = angle > turn ? from.slerp(turn / angle, to) : to;
  action.base_T_tcp_target.linear() = q.toRotationMatrix();
  action.base_T_tcp_target.translation() = from_p + move;
  commanded_ = action.base_T_tcp_target.translation();
  return action;
}

}  // namespace tts::policy
