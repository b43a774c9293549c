#pragma once
// RobotBackend of the human hand (robots/human_hand/hand.urdf): a free-floating hand, no arm,
// moved kinematically along the streamed TCP targets, its digits grasping by force and
// friction through the same SimGripper as the Panda's fingers.
//
// Motion. Six virtual joints (x, y, z of the TCP in the base frame, then Z-Y-X angles at the
// TCP) carry the hand. Each TCP target is reached along a straight line in those coordinates
// by the time the next one is due (the period between the last two commands): the hand moves
// through the stream of targets continuously, one command period behind it, at most at
// max_speed_mps / max_angular_speed_rps. Stiff, strong motors hold it on that path, so
// objects it touches are pushed by it and do not push it back ("moved kinematically"), while
// everything it touches still moves by contact physics.
//
// The ghost Panda. A demonstrator that plans for a Panda (controllers/expert) reads
// ReadState().q as its planning start. The backend therefore keeps a ghost configuration of
// the Panda arm whose TCP is the hand's target: CommandTcp solves the Panda IK for the target,
// seeded from the previous ghost (as SimRobotBackend does from its goal), and CommandJoints
// takes the Panda FK of q as the target. ReadState reports q = that ghost and dq = the ghost
// joint velocity of the hand's actual TCP twist (damped least squares through the ghost's
// Jacobian), so "at rest" means the hand is at rest. The ghost exists only so a Panda-planning
// demonstrator can drive the hand: a human's joints are not recorded (datasets store zeros).
// base_T_tcp, the gripper width and the grasp state are the hand's own.

#include <string>

#include "robots/bullet/bullet_robot.h"
#include "robots/kinematics/inverse_kinematics.h"
#include "robots/sim/sim_backend.h"
#include "robots/sim/sim_gripper.h"

namespace tts::robots {

// The gripper of hand.urdf: the finger block leads, the thumb mimics it; the Franka Hand's
// forces and stall detection.
inline SimGripperOptions HandDigitsOptions() {
  SimGripperOptions o;
  o.finger_joint = "hand_finger_joint";
  return o;
}

struct HumanHandOptions {
  std::string base_link = "hand_base";
  std::string tcp_link = "hand_tcp";
  SimGripperOptions gripper = HandDigitsOptions();
  double max_speed_mps = 1.0;          // of the TCP between targets
  double max_angular_speed_rps = 3.0;  // of each virtual angle between targets
  // A target that comes this long or longer after the previous one (or the first) is
  // approached over this time (or longer, by the speed limits).
  double max_command_period_s = 0.2;
  // Motors of the virtual joints: Bullet's gains (kp = 0.5 halves the tracking error every
  // step, kd = 1 with velocity feed-forward) and their force caps, well above anything the
  // scenes' objects can push with (0.1-0.2 kg) but finite, so a collision stays a collision.
  double kp = 0.5;
  double kd = 1.0;
  double max_force_n = 300.0;
  double max_torque_nm = 30.0;
  // The ghost Panda's chain and its IK (SimRobotBackend's defaults).
  std::string ghost_base_link = "panda_link0";
  std::string ghost_tcp_link = "panda_tcp";
  IkOptions ik;
};

class HumanHandBackend final : public SimBackend {
 public:
  using Vector6d = Eigen::Matrix<double, 6, 1>;  // the virtual joints

  // `hand`: the hand in the world, its base link at the Panda's base pose. `ghost_arm`: the
  // Panda (panda.urdf). Throws std::invalid_argument if the hand's chain base -> TCP is not
  // the six virtual joints of hand.urdf or the ghost's chain has not 7 joints.
  HumanHandBackend(BulletRobot* hand, const RobotDescription& ghost_arm, const HumanHandOptions& options = {});

  RobotState ReadState() const override;
  void CommandJoints(const Vector7d& q_target) override;
  bool CommandTcp(const Eigen::Isometry3d& base_T_tcp_target) override;
  void GripperMove(double width_m, double speed_mps) override;
  void GripperGrasp(double width_m, double speed_mps, double force_n, double epsilon_inner_m,
                    double epsilon_outer_m) override;
  void GripperStop() override;

  // Puts the hand at rest at the ghost's TCP for q, the ghost at q, the digits at the width.
  void Reset(const Vector7d& q, double gripper_width_m) override;
  void Servo(double dt_s) override;
  // The ghost Panda's IK.
  const InverseKinematics& ik() const override { return ik_; }

  // The hand's virtual joint values (x, y, z m; yaw, pitch, roll rad) that put the TCP at
  // base_T_tcp, of the equivalent angle triples the one nearest `near` (no 2π jumps).
  static Vector6d VirtualJoints(const Eigen::Isometry3d& base_T_tcp, const Vector6d& near);
  // The TCP pose of virtual joint values (the URDF's chain, in closed form).
  static Eigen::Isometry3d VirtualPose(const Vector6d& v);

 private:
  Vector6d Reference(double t_s) const;  // the virtual joints' path at time t
  void SetTarget(const Eigen::Isometry3d& base_T_tcp);
  Vector6d Measured() const;

  BulletRobot* hand_;
  HumanHandOptions options_;
  KinematicChain hand_chain_;  // hand_base -> hand_tcp
  InverseKinematics ik_;       // the ghost Panda
  SimGripper gripper_;
  int virtual_joint_[6];
  Vector7d lower_, upper_;  // the ghost's limits
  Vector7d ghost_q_ = Vector7d::Zero();
  // The current segment: from `from_` at t0 to `to_` at t0 + duration.
  Vector6d from_ = Vector6d::Zero(), to_ = Vector6d::Zero();
  double segment_start_s_ = 0.0, segment_duration_s_ = 0.0;
  double last_command_s_ = -1.0;  // < 0: none since Reset
  double time_s_ = 0.0;
};

}  // namespace tts::robots
