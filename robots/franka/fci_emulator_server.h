#pragma once
// The beginning of the FCI emulator (issue 14): the robot side of libfranka's research
// interface, as far as it is done. It listens on the robot service's TCP port (1337 unless
// given), answers libfranka's Connect request with the research-interface version of the
// libfranka headers it is built with (research_interface/robot/service_types.h, included from
// the libfranka sources, not copied), and then sends the robot state over UDP at 1 kHz to the
// port the client named, filled from a state source (the simulated Panda in the Bullet world).
// franka::Robot(ip) connects to it and readOnce() returns the simulated arm's q, dq and O_T_EE.
//
// NOT IMPLEMENTED yet: motion commands (Move / StopMove and the UDP RobotCommand stream), the
// setters (collision behaviour, impedances, load, ...), error reporting, the gripper service
// (port 1338). A request other than Connect is answered with kCommandNotPossibleRejected-style
// status where the protocol has one, and logged. There is no `tts franka-emulator` command yet.

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <thread>

#include "robots/robot_backend.h"

namespace tts::robots {

struct FciEmulatorOptions {
  std::string host = "127.0.0.1";  // listen here only
  uint16_t port = 1337;            // the robot service; 0: any free port (tests)
  // Answer Connect as a robot with another research-interface version (tests of the refusal).
  int version_override = -1;
};

class FciEmulatorServer {
 public:
  // `state` is called from the 1 kHz sender thread; it must be thread-safe.
  FciEmulatorServer(std::function<RobotState()> state, FciEmulatorOptions options = {});
  ~FciEmulatorServer();
  FciEmulatorServer(const FciEmulatorServer&) = delete;
  FciEmulatorServer& operator=(const FciEmulatorServer&) = delete;

  // The TCP port it listens on.
  uint16_t port() const { return port_; }
  // State messages sent so far.
  uint64_t messages_sent() const { return message_id_.load(); }
  // The research-interface version of the headers it was built with.
  static int BuiltVersion();

 private:
  void Serve();
  void SendStates(uint32_t client_ip_be, uint16_t udp_port);

  std::function<RobotState()> state_;
  FciEmulatorOptions options_;
  int listen_fd_ = -1;
  uint16_t port_ = 0;
  std::atomic<bool> stop_{false};
  std::atomic<uint64_t> message_id_{0};
  std::thread server_;
  std::thread sender_;
};

}  // namespace tts::robots
