#include "robots/franka/fci_emulator_server.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <iostream>
#include <stdexcept>

#include <research_interface/robot/rbk_types.h>
#include <research_interface/robot/service_types.h>

namespace tts::robots {
namespace {

namespace ri = research_interface::robot;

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
    pollfd pfd{fd, POLLIN, 0};
    if (stop.load()) return false;
    if (poll(&pfd, 1, 50) <= 0) continue;
    const ssize_t got = recv(fd, p, n, 0);
    if (got <= 0) return false;
    p += got;
    n -= static_cast<size_t>(got);
  }
  return true;
}

ri::RobotState ToWire(const RobotState& s, uint64_t id) {
  ri::RobotState w;
  std::memset(&w, 0, sizeof(w));
  w.message_id = id;
  w.O_T_EE = ColumnMajor(s.base_T_tcp);
  w.O_T_EE_d = w.O_T_EE;
  w.O_T_EE_c = w.O_T_EE;
  // The Franka Hand's flange -> TCP (FACTS.md): 0.1034 m along z, turned -π/4 about z.
  Eigen::Isometry3d f_t_ee = Eigen::Isometry3d::Identity();
  f_t_ee.linear() = Eigen::AngleAxisd(-M_PI / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  f_t_ee.translation() = Eigen::Vector3d(0, 0, 0.1034);
  w.F_T_EE = ColumnMajor(f_t_ee);
  w.NE_T_EE = ColumnMajor(Eigen::Isometry3d::Identity());
  w.F_T_NE = w.F_T_EE;
  w.EE_T_K = ColumnMajor(Eigen::Isometry3d::Identity());
  w.m_ee = 0.73;
  for (int i = 0; i < 7; ++i) {
    w.q[i] = w.q_d[i] = w.theta[i] = s.q[i];
    w.dq[i] = w.dtheta[i] = s.dq[i];
  }
  w.motion_generator_mode = ri::MotionGeneratorMode::kIdle;
  w.controller_mode = ri::ControllerMode::kJointImpedance;
  w.robot_mode = ri::RobotMode::kIdle;
  w.control_command_success_rate = 1.0;
  return w;
}

}  // namespace

int FciEmulatorServer::BuiltVersion() { return ri::kVersion; }

FciEmulatorServer::FciEmulatorServer(std::function<RobotState()> state, FciEmulatorOptions options)
    : state_(std::move(state)), options_(std::move(options)) {
  listen_fd_ = socket(AF_INET, SOCK_STREAM, 0);
  if (listen_fd_ < 0) throw std::runtime_error("franka emulator: cannot create a TCP socket");
  const int one = 1;
  setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one));
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(options_.port);
  if (inet_pton(AF_INET, options_.host.c_str(), &addr.sin_addr) != 1)
    throw std::invalid_argument("franka emulator: --host: expected an IPv4 address, got '" + options_.host + "'");
  if (bind(listen_fd_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0 || listen(listen_fd_, 1) != 0) {
    close(listen_fd_);
    throw std::runtime_error("franka emulator: cannot listen on " + options_.host + ":" +
                             std::to_string(options_.port) + ": " + std::strerror(errno));
  }
  socklen_t len = sizeof(addr);
  getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&addr), &len);
  port_ = ntohs(addr.sin_port);
  server_ = std::thread([this] { Serve(); });
}

FciEmulatorServer::~FciEmulatorServer() {
  stop_ = true;
  if (server_.joinable()) server_.join();
  if (sender_.joinable()) sender_.join();
  close(listen_fd_);
}

void FciEmulatorServer::Serve() {
  while (!stop_) {
    pollfd pfd{listen_fd_, POLLIN, 0};
    if (poll(&pfd, 1, 50) <= 0) continue;
    sockaddr_in peer{};
    socklen_t len = sizeof(peer);
    const int fd = accept(listen_fd_, reinterpret_cast<sockaddr*>(&peer), &len);
    if (fd < 0) continue;
    // One client at a time, as a robot: requests until it hangs up.
    while (!stop_) {
      ri::CommandHeader header;
      if (!ReadAll(fd, &header, sizeof(header), stop_)) break;
      if (header.size < sizeof(header) || header.size > 1 << 20) break;
      std::vector<uint8_t> payload(header.size - sizeof(header));
      if (!ReadAll(fd, payload.data(), payload.size(), stop_)) break;
      if (header.command == ri::Command::kConnect && payload.size() == sizeof(ri::Connect::Request)) {
        ri::Connect::Request request(0);
        std::memcpy(static_cast<void*>(&request), payload.data(), sizeof(request));
        const bool same = options_.version_override < 0 || options_.version_override == ri::kVersion;
        const ri::Connect::Response response(same ? ri::Connect::Status::kSuccess
                                                  : ri::Connect::Status::kIncompatibleLibraryVersion);
        ri::CommandMessage<ri::Connect::Response> message(
            ri::CommandHeader(ri::Command::kConnect, header.command_id,
                              sizeof(ri::CommandMessage<ri::Connect::Response>)),
            response);
        if (!same) {  // the version field follows the one-byte status in the packed payload
          const ri::Version v = static_cast<ri::Version>(options_.version_override);
          std::memcpy(message.payload.data() + sizeof(ri::Connect::Status), &v, sizeof(v));
        }
        send(fd, &message, sizeof(message), MSG_NOSIGNAL);
        if (same && !sender_.joinable())
          sender_ = std::thread([this, ip = peer.sin_addr.s_addr, udp = request.udp_port] { SendStates(ip, udp); });
      } else {
        std::cerr << "franka emulator: command " << static_cast<uint32_t>(header.command)
                  << " is not implemented; closing the connection\n";
        break;
      }
    }
    close(fd);
    stop_ = true;  // one session per emulator for now
  }
}

void FciEmulatorServer::SendStates(uint32_t client_ip_be, uint16_t udp_port) {
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) return;
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_addr.s_addr = client_ip_be;
  to.sin_port = htons(udp_port);
  auto next = std::chrono::steady_clock::now();
  while (!stop_) {
    const ri::RobotState wire = ToWire(state_(), ++message_id_);
    sendto(fd, &wire, sizeof(wire), 0, reinterpret_cast<sockaddr*>(&to), sizeof(to));
    next += std::chrono::microseconds(1000);
    std::this_thread::sleep_until(next);
  }
  close(fd);
}

}  // namespace tts::robots
