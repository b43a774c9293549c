#pragma once
// The FCI emulator (issue 14): the robot side of libfranka's research interface over real
// sockets, on a simulated Panda (an EmulatedArm). One 1 kHz clock thread runs from
// construction to destruction and lets the simulated world's time pass whether or not a client
// is connected, as a robot's does. Two services, each speaking the protocol of the libfranka
// headers it is built with (research_interface/{robot,gripper}/*.h, included from the libfranka
// sources, not copied), one client at a time each:
//
// - the robot service on TCP 1337 (libfranka always connects there): Connect answered with the
//   research-interface version, then every clock tick sends the robot state over UDP to the
//   port the client named and applies the client's RobotCommand datagrams (joint positions);
// - the gripper service on TCP 1338 (franka::Gripper's port): Connect, then the gripper state
//   (width, max width, is_grasped) over UDP at 100 Hz; Homing, Move and Grasp start the
//   simulated Franka Hand's operation and are answered when the physics ends it (Move:
//   kSuccess within 2 mm of the width, else kUnsuccessful; Grasp: kSuccess if the fingers
//   stopped within [width − ε_inner, width + ε_outer], else kUnsuccessful, as franka::Gripper
//   reads them: true/false); Stop ends a running one, which is answered kAborted (libfranka
//   throws "Command aborted!"), and is answered kSuccess. A new Move or Grasp while one runs
//   aborts the old one the same way. Grasping is the simulation's: force and friction.
//
// Motions: Move with the joint-position motion generator (any controller mode) is accepted;
// the commanded positions are checked as a robot does (joint limits, and the velocity,
// acceleration and jerk their differences imply, against the Panda's limits): a violation
// ends the motion as a reflex (robot mode kReflex, last_motion_errors set, Move answered
// kReflexAborted, so libfranka throws a ControlException). motion_generation_finished ends it
// with kSuccess. StopMove, SetCollisionBehavior, SetJointImpedance, SetCartesianImpedance,
// SetLoad, SetEEToK, SetNEToEE are accepted and answered kSuccess (their values are not
// emulated), AutomaticErrorRecovery clears a reflex.
//
// NOT IMPLEMENTED: the other motion generators (joint velocity, Cartesian), torque control,
// the model library, more than one client per service. A request it does not implement closes
// the connection with a message on stderr.

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "robots/franka/emulated_arm.h"
#include "robots/safety/safety_limits.h"

namespace tts::robots {

struct FciEmulatorOptions {
  std::string host = "127.0.0.1";  // listen here only
  uint16_t port = 1337;            // the robot service
  uint16_t gripper_port = 1338;    // the gripper service
  bool gripper = true;             // serve the gripper (a Panda with a Franka Hand)
  // Answer Connect as a robot with another research-interface version (tests of the refusal).
  int version_override = -1;
  // Relative slack on the velocity/acceleration/jerk checks (a robot's are not exact either).
  double limit_tolerance = 0.05;
};

struct FciEmulatorStats {
  uint64_t states_sent = 0;
  uint64_t commands_received = 0;
  uint64_t commands_missed = 0;  // state messages of a running motion that no command answered
  int reflexes = 0;
  std::string last_reflex;        // why, in words
  uint64_t gripper_commands = 0;  // Homing, Move, Grasp, Stop received
  uint64_t gripper_states_sent = 0;
};

class FciEmulatorServer {
 public:
  // `arm` must outlive this; it is touched from the emulator's threads (see EmulatedArm).
  FciEmulatorServer(EmulatedArm* arm, SafetyLimits limits, FciEmulatorOptions options = {});
  ~FciEmulatorServer();
  FciEmulatorServer(const FciEmulatorServer&) = delete;
  FciEmulatorServer& operator=(const FciEmulatorServer&) = delete;

  uint16_t port() const { return port_; }
  uint16_t gripper_port() const { return gripper_port_; }
  FciEmulatorStats stats() const;
  // The research-interface version of the headers it was built with.
  static int BuiltVersion();
  // The gripper's research-interface version of the headers it was built with.
  static int BuiltGripperVersion();

 private:
  struct Session;
  struct GripperSession;
  void Serve();
  void ServeGripper();
  void Clock();
  void ApplyRobotCommands(Session* session);
  void SendRobotState(Session* session, const RobotState& measured);
  void TickGripper(GripperSession* session, bool send_state);

  EmulatedArm* arm_;
  SafetyLimits limits_;
  FciEmulatorOptions options_;
  int listen_fd_ = -1;
  int gripper_listen_fd_ = -1;
  uint16_t port_ = 0;
  uint16_t gripper_port_ = 0;
  std::atomic<bool> stop_{false};
  mutable std::mutex stats_mutex_;
  FciEmulatorStats stats_;
  std::mutex sessions_mutex_;  // guards the two pointers below (not the sessions)
  std::shared_ptr<Session> session_;
  std::shared_ptr<GripperSession> gripper_session_;
  uint64_t message_id_ = 0;  // of robot states; the clock thread's
  std::thread server_, gripper_server_, clock_;
};

}  // namespace tts::robots
