#include "robots/franka/fci_emulator_server.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <research_interface/robot/error.h>
#include <research_interface/robot/rbk_types.h>
#include <research_interface/robot/service_types.h>

namespace tts::robots {
namespace {

namespace ri = research_interface::robot;
constexpr double kTick = 0.001;  // the FCI's 1 kHz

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

  template <typename T>
  void Reply(uint32_t id, typename T::Status status) {
    const typename T::Response response(status);
    const ri::CommandMessage<typename T::Response> message(
        ri::CommandHeader(T::kCommand, id, sizeof(ri::CommandMessage<typename T::Response>)), response);
    send(tcp_fd, &message, sizeof(message), MSG_NOSIGNAL);
  }
};

int FciEmulatorServer::BuiltVersion() { return ri::kVersion; }

FciEmulatorServer::FciEmulatorServer(EmulatedArm* arm, SafetyLimits limits, FciEmulatorOptions options)
    : arm_(arm), limits_(std::move(limits)), options_(std::move(options)) {
  listen_fd_ = socket(AF_INET, SOCK_STREAM, 0);
  if (listen_fd_ < 0) throw std::runtime_error("franka emulator: cannot create a TCP socket");
  const int one = 1;
  setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one));
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(options_.port);
  if (inet_pton(AF_INET, options_.host.c_str(), &addr.sin_addr) != 1) {
    close(listen_fd_);
    throw std::invalid_argument("franka emulator: host: expected an IPv4 address, got '" + options_.host + "'");
  }
  if (bind(listen_fd_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0 || listen(listen_fd_, 1) != 0) {
    const std::string why = std::strerror(errno);
    close(listen_fd_);
    throw std::runtime_error("franka emulator: cannot listen on " + options_.host + ":" +
                             std::to_string(options_.port) + ": " + why);
  }
  socklen_t len = sizeof(addr);
  getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&addr), &len);
  port_ = ntohs(addr.sin_port);
  server_ = std::thread([this] { Serve(); });
}

FciEmulatorServer::~FciEmulatorServer() {
  stop_ = true;
  if (server_.joinable()) server_.join();
  close(listen_fd_);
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
    Session session;
    session.tcp_fd = accept(listen_fd_, reinterpret_cast<sockaddr*>(&peer), &len);
    if (session.tcp_fd < 0) continue;
    std::atomic<bool> session_over{false};
    std::thread loop;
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
          if (same && !loop.joinable()) {
            session.udp_fd = socket(AF_INET, SOCK_DGRAM, 0);
            sockaddr_in local{};
            local.sin_family = AF_INET;
            inet_pton(AF_INET, options_.host.c_str(), &local.sin_addr);
            bind(session.udp_fd, reinterpret_cast<sockaddr*>(&local), sizeof(local));
            session.client_udp.sin_family = AF_INET;
            session.client_udp.sin_addr = peer.sin_addr;
            session.client_udp.sin_port = htons(udp_port);
            loop = std::thread([this, &session, &session_over] {
              while (!stop_ && !session_over) Loop(&session);
            });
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
    session_over = true;
    if (loop.joinable()) loop.join();
    close(session.tcp_fd);
    if (session.udp_fd >= 0) close(session.udp_fd);
  }
}

// One 1 kHz tick: take the newest command, move the arm, send the state.
void FciEmulatorServer::Loop(Session* s) {
  static thread_local auto next = std::chrono::steady_clock::now();
  static thread_local uint64_t message_id = 0;
  std::vector<ri::RobotCommand> commands;
  ri::RobotCommand incoming;
  while (recv(s->udp_fd, &incoming, sizeof(incoming), MSG_DONTWAIT) == static_cast<ssize_t>(sizeof(incoming)))
    commands.push_back(incoming);
  const RobotState measured_now = arm_->Read();
  {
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
    for (const ri::RobotCommand& command : commands) {
      if (!s->moving) break;
      if (command.message_id <= s->last_command_id) continue;
      const uint64_t span = s->last_command_id == 0 ? 1 : command.message_id - s->last_command_id;
      missed += span - 1;
      s->last_command_id = command.message_id;
      const double dt = kTick * static_cast<double>(span);
      Vector7d q_c;
      for (int i = 0; i < 7; ++i) q_c[i] = command.motion.q_c[i];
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
      if (command.motion.motion_generation_finished) {
        s->moving = false;
        s->Reply<ri::Move>(s->move_id, ri::Move::Status::kSuccess);
      }
    }
    std::lock_guard<std::mutex> stats_lock(stats_mutex_);
    stats_.commands_received += commands.size();
    stats_.commands_missed += missed;
  }

  arm_->Advance(kTick);
  const RobotState measured = arm_->Read();

  ri::RobotState w;
  std::memset(static_cast<void*>(&w), 0, sizeof(w));
  w.message_id = ++message_id;
  w.O_T_EE = ColumnMajor(measured.base_T_tcp);
  w.O_T_EE_d = w.O_T_EE_c = w.O_T_EE;
  // The Franka Hand's flange -> TCP (FACTS.md): 0.1034 m along z, turned -π/4 about z.
  Eigen::Isometry3d f_t_ee = Eigen::Isometry3d::Identity();
  f_t_ee.linear() = Eigen::AngleAxisd(-M_PI / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  f_t_ee.translation() = Eigen::Vector3d(0, 0, 0.1034);
  w.F_T_EE = w.F_T_NE = ColumnMajor(f_t_ee);
  w.NE_T_EE = w.EE_T_K = ColumnMajor(Eigen::Isometry3d::Identity());
  w.m_ee = 0.73;
  {
    std::lock_guard<std::mutex> lock(s->mutex);
    for (int i = 0; i < 7; ++i) {
      w.q[i] = w.theta[i] = measured.q[i];
      w.dq[i] = w.dtheta[i] = measured.dq[i];
      w.q_d[i] = s->q_d[i];
      w.dq_d[i] = s->dq_d[i];
      w.ddq_d[i] = s->ddq_d[i];
    }
    w.motion_generator_mode = s->moving ? ri::MotionGeneratorMode::kJointPosition : ri::MotionGeneratorMode::kIdle;
    w.controller_mode = s->moving ? s->controller_mode : ri::ControllerMode::kJointImpedance;
    w.robot_mode = s->reflex ? ri::RobotMode::kReflex : s->moving ? ri::RobotMode::kMove : ri::RobotMode::kIdle;
    w.reflex_reason = s->last_motion_errors;
    w.control_command_success_rate = 1.0;
  }
  sendto(s->udp_fd, &w, sizeof(w), 0, reinterpret_cast<sockaddr*>(&s->client_udp), sizeof(s->client_udp));
  {
    std::lock_guard<std::mutex> stats_lock(stats_mutex_);
    ++stats_.states_sent;
  }
  next += std::chrono::microseconds(1000);
  const auto now = std::chrono::steady_clock::now();
  if (next < now - std::chrono::milliseconds(20)) next = now;  // fell far behind: do not burst
  std::this_thread::sleep_until(next);
}

}  // namespace tts::robots
