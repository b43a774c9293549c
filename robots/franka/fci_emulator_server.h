#pragma once
// The FCI emulator's robot service (issue 14), as far as it is done: the robot side of
// libfranka's research interface over real sockets. It listens on the robot service's TCP port
// (1337; libfranka always connects there), answers Connect with the research-interface version
// of the libfranka headers it is built with (research_interface/robot/*.h, included from the
// libfranka sources, not copied), then runs a 1 kHz loop: it sends the robot state over UDP to
// the port the client named, takes the client's RobotCommand datagrams, and moves an
// EmulatedArm (the simulated Panda) along the commanded joint positions.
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
// the model library, the gripper service (port 1338), more than one client per emulator, and
// the `tts franka-emulator` command. A request it does not implement closes the connection
// with a message on stderr.

#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>

#include "robots/franka/emulated_arm.h"
#include "robots/safety/safety_limits.h"

namespace tts::robots {

struct FciEmulatorOptions {
  std::string host = "127.0.0.1";  // listen here only
  uint16_t port = 1337;            // the robot service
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
  std::string last_reflex;  // why, in words
};

class FciEmulatorServer {
 public:
  // `arm` must outlive this; it is only touched from the emulator's loop thread.
  FciEmulatorServer(EmulatedArm* arm, SafetyLimits limits, FciEmulatorOptions options = {});
  ~FciEmulatorServer();
  FciEmulatorServer(const FciEmulatorServer&) = delete;
  FciEmulatorServer& operator=(const FciEmulatorServer&) = delete;

  uint16_t port() const { return port_; }
  FciEmulatorStats stats() const;
  // The research-interface version of the headers it was built with.
  static int BuiltVersion();

 private:
  struct Session;
  void Serve();
  void Loop(Session* session);

  EmulatedArm* arm_;
  SafetyLimits limits_;
  FciEmulatorOptions options_;
  int listen_fd_ = -1;
  uint16_t port_ = 0;
  std::atomic<bool> stop_{false};
  mutable std::mutex stats_mutex_;
  FciEmulatorStats stats_;
  std::thread server_;
};

}  // namespace tts::robots
