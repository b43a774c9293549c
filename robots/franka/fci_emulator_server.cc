#include "robots/franka/fci_emulator_server.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <deque>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <research_interface/gripper/types.h>
#include <research_interface/robot/error.h>
#include <research_interface/robot/rbk_types.h>
#include <research_interface/robot/service_types.h>

namespace tts::robots {
namespace {

namespace ri = research_interface::robot;
namespace rg = research_interface::gripper;
constexpr double kTick = 0.001;         // the FCI's 1 kHz
constexpr int kGripperStateEvery = 10;  // ticks: the gripper's state at 100 Hz
constexpr double kGripperMaxWidth = 0.08;
constexpr size_t kSuccessWindow = 100;  // control_command_success_rate: over the last 100 commands

// libfranka's wire structs are packed: their std::array members (and whole structs in a
// vector) can sit at any address, so they are read and written through memcpy at their
// offsets into aligned locals, never through a reference (UBSan: misaligned access).
template <typename T>
T ReadAt(const void* object, size_t offset) {
  T out;
  std::memcpy(&out, static_cast<const uint8_t*>(object) + offset, sizeof(T));
  return out;
}
template <typename T>
void WriteAt(void* object, size_t offset, const T& value) {
  std::memcpy(static_cast<uint8_t*>(object) + offset, &value, sizeof(T));
}
// A member of robot state bytes `w`, written as the member's own type.
#define TTS_PUT(w, member, value) \
  WriteAt<decltype(ri::RobotState::member)>((w).data(), offsetof(ri::RobotState, member), (value))
std::array<double, 7> ToArray7(const Vector7d& v) {
  std::array<double, 7> a{};
  Eigen::Map<Vector7d>(a.data()) = v;
  return a;
}

int UdpSocketOn(const std::string& host) {
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in local{};
  local.sin_family = AF_INET;
  inet_pton(AF_INET, host.c_str(), &local.sin_addr);
  bind(fd, reinterpret_cast<sockaddr*>(&local), sizeof(local));
  return fd;
}

int ListenOn(const std::string& host, uint16_t port, uint16_t* bound_port) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) throw std::runtime_error("franka emulator: cannot create a TCP socket");
  const int one = 1;
  setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one));
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(port);
  if (inet_pton(AF_INET, host.c_str(), &addr.sin_addr) != 1) {
    close(fd);
    throw std::invalid_argument("franka emulator: host: expected an IPv4 address, got '" + host + "'");
  }
  if (bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0 || listen(fd, 1) != 0) {
    const std::string why = std::strerror(errno);
    close(fd);
    throw std::runtime_error("franka emulator: cannot listen on " + host + ":" + std::to_string(port) + ": " + why);
  }
  socklen_t len = sizeof(addr);
  getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len);
  *bound_port = ntohs(addr.sin_port);
  return fd;
}

// Column-major 4×4, as libfranka's std::array<double, 16>.
std::array<double, 16> ColumnMajor(const Eigen::Isometry3d& t) {
  std::array<double, 16> out{};
  Eigen::Map<Eigen::Matrix4d>(out.data()) = t.matrix();
  return out;
}

// Reads exactly n bytes; false if the peer closed or stop was asked.
bool ReadAll(int fd, void* data, size_t n, const std::atomic<bool>& stop) {
  auto* p = static_cast<uint8_t*>(data);
  while (n > 0) {
    if (stop.load()) return false;
    pollfd pfd{fd, POLLIN, 0};
    if (poll(&pfd, 1, 50) <= 0) continue;
    const ssize_t got = recv(fd, p, n, 0);
    if (got <= 0) return false;
    p += got;
    n -= static_cast<size_t>(got);
  }
  return true;
}

}  // namespace

// One connected client: its sockets and the motion it runs.
struct FciEmulatorServer::Session {
  ~Session() {
    if (tcp_fd >= 0) close(tcp_fd);
    if (udp_fd >= 0) close(udp_fd);
  }
  int tcp_fd = -1;
  int udp_fd = -1;
  sockaddr_in client_udp{};
  std::mutex mutex;  // guards everything below and TCP sends
  bool moving = false;
  uint32_t move_id = 0;
  ri::ControllerMode controller_mode = ri::ControllerMode::kJointImpedance;
  bool reflex = false;
  std::array<bool, 41> last_motion_errors{};
  Vector7d q_d = Vector7d::Zero(), dq_d = Vector7d::Zero(), ddq_d = Vector7d::Zero();
  bool has_q_d = false;
  uint64_t last_command_id = 0;  // state message id the last applied command answered
  std::deque<bool> answered;     // of the last kSuccessWindow state messages of motions

  void Count(uint64_t missed) {
    for (uint64_t k = 0; k < missed && k < kSuccessWindow; ++k) answered.push_back(false);
    answered.push_back(true);
    while (answered.size() > kSuccessWindow) answered.pop_front();
  }
  double SuccessRate() const {
    if (answered.empty()) return 1.0;
    size_t ok = 0;
    for (bool a : answered) ok += a;
    return static_cast<double>(ok) / static_cast<double>(answered.size());
  }

  template <typename T>
  void Reply(uint32_t id, typename T::Status status) {
    const typename T::Response response(status);
    const ri::CommandMessage<typename T::Response> message(
        ri::CommandHeader(T::kCommand, id, sizeof(ri::CommandMessage<typename T::Response>)), response);
    send(tcp_fd, &message, sizeof(message), MSG_NOSIGNAL);
  }
};

// One connected franka::Gripper: its sockets and the operation that runs.
struct FciEmulatorServer::GripperSession {
  ~GripperSession() {
    if (tcp_fd >= 0) close(tcp_fd);
    if (udp_fd >= 0) close(udp_fd);
  }
  int tcp_fd = -1;
  int udp_fd = -1;
  sockaddr_in client_udp{};
  bool connected = false;
  std::mutex mutex;  // guards everything below and TCP sends
  // The running operation (Homing, Move or Grasp) that is answered when it ends.
  bool pending = false;
  rg::Command pending_command = rg::Command::kMove;
  uint32_t pending_id = 0;
  double goal_width = 0;
  uint32_t state_id = 0;

  template <typename T>
  void Reply(uint32_t id, typename T::Status status) {
    const typename T::Response response(status);
    const rg::CommandMessage<typename T::Response> message(
        rg::CommandHeader(T::kCommand, id, sizeof(rg::CommandMessage<typename T::Response>)), response);
    send(tcp_fd, &message, sizeof(message), MSG_NOSIGNAL);
  }
  // Answers the running operation, if any, with `status` (all three share one Status enum).
  void Finish(rg::Move::Status status) {
    if (!pending) return;
    pending = false;
    switch (pending_command) {
      case rg::Command::kHoming:
        Reply<rg::Homing>(pending_id, static_cast<rg::Homing::Status>(status));
        break;
      case rg::Command::kGrasp:
        Reply<rg::Grasp>(pending_id, static_cast<rg::Grasp::Status>(status));
        break;
      default:
        Reply<rg::Move>(pending_id, status);
        break;
    }
  }
};

int FciEmulatorServer::BuiltVersion() { return ri::kVersion; }
int FciEmulatorServer::BuiltGripperVersion() { return rg::kVersion; }

FciEmulatorServer::FciEmulatorServer(EmulatedArm* arm, SafetyLimits limits, FciEmulatorOptions options)
    : arm_(arm), limits_(std::move(limits)), options_(std::move(options)) {
  listen_fd_ = ListenOn(options_.host, options_.port, &port_);
  if (options_.gripper) {
    try {
      gripper_listen_fd_ = ListenOn(options_.host, options_.gripper_port, &gripper_port_);
    } catch (...) {
      close(listen_fd_);
      throw;
    }
  }
  clock_ = std::thread([this] { Clock(); });
  server_ = std::thread([this] { Serve(); });
  if (options_.gripper) gripper_server_ = std::thread([this] { ServeGripper(); });
}

FciEmulatorServer::~FciEmulatorServer() {
  stop_ = true;
  if (server_.joinable()) server_.join();
  if (gripper_server_.joinable()) gripper_server_.join();
  if (clock_.joinable()) clock_.join();
  close(listen_fd_);
  if (gripper_listen_fd_ >= 0) close(gripper_listen_fd_);
}

FciEmulatorStats FciEmulatorServer::stats() const {
  std::lock_guard<std::mutex> lock(stats_mutex_);
  return stats_;
}

void FciEmulatorServer::Serve() {
  while (!stop_) {
    pollfd pfd{listen_fd_, POLLIN, 0};
    if (poll(&pfd, 1, 50) <= 0) continue;
    sockaddr_in peer{};
    socklen_t len = sizeof(peer);
    auto shared = std::make_shared<Session>();
    Session& session = *shared;
    session.tcp_fd = accept(listen_fd_, reinterpret_cast<sockaddr*>(&peer), &len);
    if (session.tcp_fd < 0) continue;
    bool published = false;
    while (!stop_) {
      ri::CommandHeader header;
      if (!ReadAll(session.tcp_fd, &header, sizeof(header), stop_)) break;
      if (header.size < sizeof(header) || header.size > (1u << 20)) break;
      std::vector<uint8_t> payload(header.size - sizeof(header));
      if (!ReadAll(session.tcp_fd, payload.data(), payload.size(), stop_)) break;
      const uint32_t id = header.command_id;
      std::unique_lock<std::mutex> lock(session.mutex);
      switch (header.command) {
        case ri::Command::kConnect: {
          if (payload.size() != sizeof(ri::Connect::Request)) break;
          uint16_t udp_port = 0;  // Request: version, then udp_port (packed)
          std::memcpy(&udp_port, payload.data() + sizeof(ri::Version), sizeof(udp_port));
          const bool same = options_.version_override < 0 || options_.version_override == ri::kVersion;
          const ri::Connect::Response response(same ? ri::Connect::Status::kSuccess
                                                    : ri::Connect::Status::kIncompatibleLibraryVersion);
          ri::CommandMessage<ri::Connect::Response> message(
              ri::CommandHeader(ri::Command::kConnect, id, sizeof(ri::CommandMessage<ri::Connect::Response>)),
              response);
          if (!same) {  // the version field follows the one-byte status in the packed payload
            const ri::Version v = static_cast<ri::Version>(options_.version_override);
            std::memcpy(message.payload.data() + sizeof(ri::Connect::Status), &v, sizeof(v));
          }
          send(session.tcp_fd, &message, sizeof(message), MSG_NOSIGNAL);
          if (same && !published) {
            session.udp_fd = UdpSocketOn(options_.host);
            session.client_udp.sin_family = AF_INET;
            session.client_udp.sin_addr = peer.sin_addr;
            session.client_udp.sin_port = htons(udp_port);
            std::lock_guard<std::mutex> sessions(sessions_mutex_);
            session_ = shared;  // the clock now serves it
            published = true;
          }
          continue;
        }
        case ri::Command::kMove: {
          ri::Move::ControllerMode controller;
          ri::Move::MotionGeneratorMode generator;
          std::memcpy(&controller, payload.data(), sizeof(controller));
          std::memcpy(&generator, payload.data() + sizeof(controller), sizeof(generator));
          if (session.moving || session.reflex) {
            session.Reply<ri::Move>(id, ri::Move::Status::kCommandNotPossibleRejected);
          } else if (generator != ri::Move::MotionGeneratorMode::kJointPosition) {
            std::cerr << "franka emulator: only the joint-position motion generator is implemented\n";
            session.Reply<ri::Move>(id, ri::Move::Status::kInvalidArgumentRejected);
          } else {
            session.moving = true;
            session.move_id = id;
            session.controller_mode =
                controller == ri::Move::ControllerMode::kCartesianImpedance   ? ri::ControllerMode::kCartesianImpedance
                : controller == ri::Move::ControllerMode::kExternalController ? ri::ControllerMode::kExternalController
                                                                              : ri::ControllerMode::kJointImpedance;
            session.last_motion_errors.fill(false);
            // A robot answers a Move twice: "started" now, and how it ended when it ends.
            session.Reply<ri::Move>(id, ri::Move::Status::kMotionStarted);
          }
          continue;
        }
        case ri::Command::kStopMove:
          if (session.moving) session.Reply<ri::Move>(session.move_id, ri::Move::Status::kPreempted);
          session.moving = false;
          session.Reply<ri::StopMove>(id, ri::StopMove::Status::kSuccess);
          continue;
        case ri::Command::kAutomaticErrorRecovery:
          session.reflex = false;
          session.Reply<ri::AutomaticErrorRecovery>(id, ri::AutomaticErrorRecovery::Status::kSuccess);
          continue;
        case ri::Command::kSetCollisionBehavior:
          session.Reply<ri::SetCollisionBehavior>(id, ri::SetCollisionBehavior::Status::kSuccess);
          continue;
        case ri::Command::kSetJointImpedance:
          session.Reply<ri::SetJointImpedance>(id, ri::SetJointImpedance::Status::kSuccess);
          continue;
        case ri::Command::kSetCartesianImpedance:
          session.Reply<ri::SetCartesianImpedance>(id, ri::SetCartesianImpedance::Status::kSuccess);
          continue;
        case ri::Command::kSetLoad:
          session.Reply<ri::SetLoad>(id, ri::SetLoad::Status::kSuccess);
          continue;
        case ri::Command::kSetEEToK:
          session.Reply<ri::SetEEToK>(id, ri::SetEEToK::Status::kSuccess);
          continue;
        case ri::Command::kSetNEToEE:
          session.Reply<ri::SetNEToEE>(id, ri::SetNEToEE::Status::kSuccess);
          continue;
        default:
          break;
      }
      std::cerr << "franka emulator: command " << static_cast<uint32_t>(header.command)
                << " is not implemented; closing the connection\n";
      break;
    }
    std::lock_guard<std::mutex> sessions(sessions_mutex_);
    if (session_ == shared) session_.reset();  // its sockets close with the clock's last copy
  }
}

void FciEmulatorServer::ServeGripper() {
  while (!stop_) {
    pollfd pfd{gripper_listen_fd_, POLLIN, 0};
    if (poll(&pfd, 1, 50) <= 0) continue;
    sockaddr_in peer{};
    socklen_t len = sizeof(peer);
    auto shared = std::make_shared<GripperSession>();
    GripperSession& session = *shared;
    session.tcp_fd = accept(gripper_listen_fd_, reinterpret_cast<sockaddr*>(&peer), &len);
    if (session.tcp_fd < 0) continue;
    while (!stop_) {
      rg::CommandHeader header;
      if (!ReadAll(session.tcp_fd, &header, sizeof(header), stop_)) break;
      if (header.size < sizeof(header) || header.size > (1u << 16)) break;
      std::vector<uint8_t> payload(header.size - sizeof(header));
      if (!ReadAll(session.tcp_fd, payload.data(), payload.size(), stop_)) break;
      const uint32_t id = header.command_id;
      const rg::Command command = header.command;
      std::lock_guard<std::mutex> lock(session.mutex);
      if (command != rg::Command::kConnect) {
        std::lock_guard<std::mutex> stats_lock(stats_mutex_);
        ++stats_.gripper_commands;
      }
      // Starts an operation answered when the physics ends it; a running one is aborted.
      auto start = [&](rg::Command which, double goal_width) {
        session.Finish(rg::Move::Status::kAborted);
        session.pending = true;
        session.pending_command = which;
        session.pending_id = id;
        session.goal_width = goal_width;
      };
      if (command == rg::Command::kConnect && payload.size() == sizeof(rg::Connect::Request)) {
        const auto udp_port = ReadAt<uint16_t>(payload.data(), offsetof(rg::Connect::Request, udp_port));
        session.Reply<rg::Connect>(id, rg::Connect::Status::kSuccess);
        if (!session.connected) {
          session.udp_fd = UdpSocketOn(options_.host);
          session.client_udp.sin_family = AF_INET;
          session.client_udp.sin_addr = peer.sin_addr;
          session.client_udp.sin_port = htons(udp_port);
          session.connected = true;
          std::lock_guard<std::mutex> sessions(sessions_mutex_);
          gripper_session_ = shared;
        }
      } else if (!session.connected) {
        std::cerr << "franka emulator: gripper command before Connect; closing the connection\n";
        break;
      } else if (command == rg::Command::kHoming && payload.empty()) {
        // Homing closes and opens the fingers to find the width; here it opens them fully.
        arm_->GripperMove(kGripperMaxWidth, 0.1);
        start(command, kGripperMaxWidth);
      } else if (command == rg::Command::kMove && payload.size() == sizeof(rg::Move::Request)) {
        const double width = ReadAt<double>(payload.data(), offsetof(rg::Move::Request, width));
        const double speed = ReadAt<double>(payload.data(), offsetof(rg::Move::Request, speed));
        if (!std::isfinite(width) || !std::isfinite(speed) || width < 0 || width > kGripperMaxWidth || speed <= 0) {
          session.Reply<rg::Move>(id, rg::Move::Status::kFail);  // libfranka: "Command failed!"
          continue;
        }
        arm_->GripperMove(width, speed);
        start(command, width);
      } else if (command == rg::Command::kGrasp && payload.size() == sizeof(rg::Grasp::Request)) {
        using R = rg::Grasp::Request;
        const double width = ReadAt<double>(payload.data(), offsetof(R, width));
        const double inner = ReadAt<double>(payload.data(), offsetof(R, epsilon));
        const double outer = ReadAt<double>(payload.data(), offsetof(R, epsilon) + sizeof(double));
        const double speed = ReadAt<double>(payload.data(), offsetof(R, speed));
        const double force = ReadAt<double>(payload.data(), offsetof(R, force));
        const bool finite = std::isfinite(width) && std::isfinite(inner) && std::isfinite(outer) &&
                            std::isfinite(speed) && std::isfinite(force);
        if (!finite || width < 0 || width > kGripperMaxWidth || inner < 0 || outer < 0 || speed <= 0 || force < 0) {
          session.Reply<rg::Grasp>(id, rg::Grasp::Status::kFail);
          continue;
        }
        arm_->GripperGrasp(width, speed, force, inner, outer);
        start(command, width);
      } else if (command == rg::Command::kStop && payload.empty()) {
        arm_->GripperStop();
        session.Finish(rg::Move::Status::kAborted);
        session.Reply<rg::Stop>(id, rg::Stop::Status::kSuccess);
      } else {
        std::cerr << "franka emulator: gripper command " << static_cast<uint16_t>(command) << " of " << header.size
                  << " bytes is not understood; closing the connection\n";
        break;
      }
    }
    std::lock_guard<std::mutex> sessions(sessions_mutex_);
    if (gripper_session_ == shared) gripper_session_.reset();
  }
}

// The emulator's clock: every millisecond the robot client's commands, the world's time, the
// robot state; every tenth the gripper's state; the end of a gripper operation when it ends.
void FciEmulatorServer::Clock() {
  auto next = std::chrono::steady_clock::now();
  uint64_t tick = 0;
  while (!stop_) {
    std::shared_ptr<Session> robot;
    std::shared_ptr<GripperSession> gripper;
    {
      std::lock_guard<std::mutex> sessions(sessions_mutex_);
      robot = session_;
      gripper = gripper_session_;
    }
    if (robot) ApplyRobotCommands(robot.get());
    arm_->Advance(kTick);
    const RobotState measured = arm_->Read();
    if (robot) SendRobotState(robot.get(), measured);
    if (gripper) TickGripper(gripper.get(), tick % kGripperStateEvery == 0);
    ++tick;
    next += std::chrono::microseconds(1000);
    const auto now = std::chrono::steady_clock::now();
    if (next < now - std::chrono::milliseconds(20)) next = now;  // fell far behind: do not burst
    std::this_thread::sleep_until(next);
  }
}

void FciEmulatorServer::TickGripper(GripperSession* s, bool send_state) {
  std::lock_guard<std::mutex> lock(s->mutex);
  // Read under the session's lock: a state read before an operation started would end it.
  const RobotState measured = arm_->Read();
  if (s->pending) {
    if (!measured.gripper_busy) {
      // Not busy any more (or never was: already there). How it ended is read off the fingers.
      bool ok = false;
      if (s->pending_command == rg::Command::kGrasp)
        ok = measured.grasp_detected;
      else
        ok = std::abs(measured.gripper_width_m - s->goal_width) < 2e-3;
      s->Finish(ok ? rg::Move::Status::kSuccess : rg::Move::Status::kUnsuccessful);
    }
  }
  if (!send_state) return;
  rg::GripperState g;
  std::memset(static_cast<void*>(&g), 0, sizeof(g));
  g.message_id = ++s->state_id;
  g.width = measured.gripper_width_m;
  g.max_width = kGripperMaxWidth;
  g.is_grasped = measured.grasp_detected;
  g.temperature = 25;
  sendto(s->udp_fd, &g, sizeof(g), 0, reinterpret_cast<sockaddr*>(&s->client_udp), sizeof(s->client_udp));
  std::lock_guard<std::mutex> stats_lock(stats_mutex_);
  ++stats_.gripper_states_sent;
}

// A clock tick's first half: the client's newest commands, checked as a robot does, move the arm.
void FciEmulatorServer::ApplyRobotCommands(Session* s) {
  using Bytes = std::array<uint8_t, sizeof(ri::RobotCommand)>;
  std::vector<Bytes> commands;
  Bytes incoming;
  while (recv(s->udp_fd, incoming.data(), incoming.size(), MSG_DONTWAIT) == static_cast<ssize_t>(incoming.size()))
    commands.push_back(incoming);
  const RobotState measured_now = arm_->Read();
  std::lock_guard<std::mutex> lock(s->mutex);
  // While idle the desired joints follow the measured ones; a motion starts from there.
  if (!s->has_q_d || !s->moving) {
    s->q_d = measured_now.q;
    s->dq_d.setZero();
    s->ddq_d.setZero();
    s->has_q_d = true;
    s->last_command_id = 0;
  }
  uint64_t missed = 0;
  // Each command answers one state message; its step spans the message ids since the last
  // command (a command libfranka did not send in time is a lost packet, as on a robot).
  for (const Bytes& command : commands) {
    if (!s->moving) break;
    const auto message_id = ReadAt<uint64_t>(command.data(), offsetof(ri::RobotCommand, message_id));
    if (message_id <= s->last_command_id) continue;
    const uint64_t span = s->last_command_id == 0 ? 1 : message_id - s->last_command_id;
    missed += span - 1;
    s->Count(span - 1);
    s->last_command_id = message_id;
    const double dt = kTick * static_cast<double>(span);
    const auto q_array = ReadAt<std::array<double, 7>>(command.data(), offsetof(ri::RobotCommand, motion.q_c));
    const Vector7d q_c = Eigen::Map<const Vector7d>(q_array.data());
    const bool finished = ReadAt<bool>(command.data(), offsetof(ri::RobotCommand, motion.motion_generation_finished));
    const Vector7d v = (q_c - s->q_d) / dt;
    const Vector7d a = (v - s->dq_d) / dt;
    const Vector7d j = (a - s->ddq_d) / dt;
    const double k = 1.0 + options_.limit_tolerance;
    std::string why;
    ri::Error error = ri::Error::kJointMotionGeneratorPositionLimitsViolation;
    for (int i = 0; i < 7 && why.empty(); ++i) {
      std::ostringstream d;
      d << "joint " << i + 1 << ": ";
      if (!std::isfinite(q_c[i]) || q_c[i] < limits_.q_lower[i] || q_c[i] > limits_.q_upper[i]) {
        d << "commanded position " << q_c[i] << " outside the joint limits";
        why = d.str();
      } else if (std::abs(v[i]) > k * limits_.max_velocity[i]) {
        d << "commanded velocity " << v[i] << " rad/s over the limit";
        why = d.str();
        error = ri::Error::kJointMotionGeneratorVelocityLimitsViolation;
      } else if (std::abs(a[i]) > k * limits_.max_acceleration[i]) {
        d << "commanded acceleration " << a[i] << " rad/s² (a velocity discontinuity)";
        why = d.str();
        error = ri::Error::kJointMotionGeneratorVelocityDiscontinuity;
      } else if (std::abs(j[i]) > k * limits_.max_jerk[i]) {
        d << "commanded jerk " << j[i] << " rad/s³ (an acceleration discontinuity)";
        why = d.str();
        error = ri::Error::kJointMotionGeneratorAccelerationDiscontinuity;
      }
    }
    if (!why.empty()) {
      s->moving = false;
      s->reflex = true;
      s->last_motion_errors[static_cast<size_t>(error)] = true;
      s->Reply<ri::Move>(s->move_id, ri::Move::Status::kReflexAborted);
      std::lock_guard<std::mutex> stats_lock(stats_mutex_);
      ++stats_.reflexes;
      stats_.last_reflex = why;
      break;
    }
    arm_->Command(q_c);
    s->ddq_d = a;
    s->dq_d = v;
    s->q_d = q_c;
    if (finished) {
      s->moving = false;
      s->Reply<ri::Move>(s->move_id, ri::Move::Status::kSuccess);
    }
  }
  std::lock_guard<std::mutex> stats_lock(stats_mutex_);
  stats_.commands_received += commands.size();
  stats_.commands_missed += missed;
}

// A clock tick's second half: the state after the world's millisecond, to the client.
void FciEmulatorServer::SendRobotState(Session* s, const RobotState& measured) {
  std::array<uint8_t, sizeof(ri::RobotState)> w{};
  TTS_PUT(w, message_id, ++message_id_);
  const std::array<double, 16> o_t_ee = ColumnMajor(measured.base_T_tcp);
  TTS_PUT(w, O_T_EE, o_t_ee);
  TTS_PUT(w, O_T_EE_d, o_t_ee);
  TTS_PUT(w, O_T_EE_c, o_t_ee);
  // The Franka Hand's flange -> TCP (Franka's documentation of the hand): 0.1034 m along z,
  // turned -π/4 about z.
  Eigen::Isometry3d f_t_ee = Eigen::Isometry3d::Identity();
  f_t_ee.linear() = Eigen::AngleAxisd(-M_PI / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  f_t_ee.translation() = Eigen::Vector3d(0, 0, 0.1034);
  TTS_PUT(w, F_T_EE, ColumnMajor(f_t_ee));
  TTS_PUT(w, F_T_NE, ColumnMajor(f_t_ee));
  TTS_PUT(w, NE_T_EE, ColumnMajor(Eigen::Isometry3d::Identity()));
  TTS_PUT(w, EE_T_K, ColumnMajor(Eigen::Isometry3d::Identity()));
  TTS_PUT(w, m_ee, 0.73);
  TTS_PUT(w, q, ToArray7(measured.q));
  TTS_PUT(w, theta, ToArray7(measured.q));
  TTS_PUT(w, dq, ToArray7(measured.dq));
  TTS_PUT(w, dtheta, ToArray7(measured.dq));
  {
    std::lock_guard<std::mutex> lock(s->mutex);
    TTS_PUT(w, q_d, ToArray7(s->q_d));
    TTS_PUT(w, dq_d, ToArray7(s->dq_d));
    TTS_PUT(w, ddq_d, ToArray7(s->ddq_d));
    TTS_PUT(w, motion_generator_mode,
            s->moving ? ri::MotionGeneratorMode::kJointPosition : ri::MotionGeneratorMode::kIdle);
    TTS_PUT(w, controller_mode, s->moving ? s->controller_mode : ri::ControllerMode::kJointImpedance);
    TTS_PUT(w, robot_mode,
            s->reflex   ? ri::RobotMode::kReflex
            : s->moving ? ri::RobotMode::kMove
                        : ri::RobotMode::kIdle);
    TTS_PUT(w, reflex_reason, s->last_motion_errors);
    TTS_PUT(w, control_command_success_rate, s->SuccessRate());
  }
  sendto(s->udp_fd, w.data(), w.size(), 0, reinterpret_cast<sockaddr*>(&s->client_udp), sizeof(s->client_udp));
  std::lock_guard<std::mutex> stats_lock(stats_mutex_);
  ++stats_.states_sent;
}

}  // namespace tts::robots
