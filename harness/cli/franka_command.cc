#include "harness/cli/franka_command.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>
#include <thread>

#include "common/config/data_path.h"
#include "harness/cli/cli_support.h"
#include "harness/cli/cli_validators.h"
#include "harness/franka/emulated_rig_arm.h"
#include "harness/world/scene_config.h"
#include "robots/franka/fci_emulator_server.h"
#include "robots/franka/franka_backend.h"
#include "robots/kinematics/inverse_kinematics.h"
#include "robots/safety/safe_backend.h"
#include "robots/tcp_path.h"
#include "robots/urdf_parser.h"

namespace tts::cli {
namespace {

std::atomic<bool> g_interrupted{false};

robots::InverseKinematics PandaIk() {
  return robots::InverseKinematics(robots::KinematicChain(
      robots::LoadUrdfFile(config::ResolveDataPath("robots/franka_panda/panda.urdf")), "panda_link0", "panda_tcp"));
}

struct EmulatorArgs {
  std::string scene = "scenarios/scenes/default.yaml";
  std::string host = "127.0.0.1";
  std::string safety;
  double seconds = 0;
};

struct MoveArgs {
  std::string backend;
  std::string robot_ip;
  std::string to;
  std::string safety;
  double speed = 0.1;
  bool realtime = true;
};

}  // namespace

void AddFrankaEmulatorCommand(CLI::App& app) {
  auto a = std::make_shared<EmulatorArgs>();
  CLI::App* cmd = app.add_subcommand(
      "franka-emulator",
      "Emulate a Franka Panda's FCI robot service (TCP 1337 + 1 kHz UDP) on a scene's simulated arm, "
      "for libfranka to connect to; joint-position motions only, no gripper service yet");
  cmd->add_option("--scene", a->scene, "scene YAML")->capture_default_str();
  cmd->add_option("--host", a->host, "IPv4 address to listen on")->capture_default_str();
  cmd->add_option("--safety", a->safety,
                  "limits YAML the robot's reflexes use (default: robots/safety/panda_safety.yaml)");
  cmd->add_option("--seconds", a->seconds, "stop after this long (0: until interrupted)")
      ->check(FiniteRange(0.0, 1e7))
      ->capture_default_str();
  cmd->callback([a] {
    const std::string scene_path = config::ResolveInputPath(a->scene);
    RequireFile(scene_path, "--scene");
    franka_emulator::EmulatedRigArm arm(world::LoadSceneConfig(scene_path));
    const robots::SafetyLimits limits =
        a->safety.empty() ? robots::PandaSafetyLimits() : robots::LoadSafetyLimits(a->safety);
    robots::FciEmulatorOptions options;
    options.host = a->host;
    robots::FciEmulatorServer emulator(&arm, limits, options);
    std::signal(SIGINT, [](int) { g_interrupted = true; });
    std::signal(SIGTERM, [](int) { g_interrupted = true; });
    std::printf("franka emulator: research interface %d on %s:%d (scene %s)\n",
                robots::FciEmulatorServer::BuiltVersion(), a->host.c_str(), emulator.port(), scene_path.c_str());
    std::fflush(stdout);
    const auto start = std::chrono::steady_clock::now();
    while (!g_interrupted) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      if (a->seconds > 0 && std::chrono::steady_clock::now() - start > std::chrono::duration<double>(a->seconds)) break;
    }
    const robots::FciEmulatorStats s = emulator.stats();
    std::printf("franka emulator: %llu states sent, %llu commands received, %llu lost, %d reflexes%s%s\n",
                static_cast<unsigned long long>(s.states_sent), static_cast<unsigned long long>(s.commands_received),
                static_cast<unsigned long long>(s.commands_missed), s.reflexes, s.reflexes ? ": " : "",
                s.last_reflex.c_str());
  });
}

void AddRobotMoveCommand(CLI::App& robot) {
  auto a = std::make_shared<MoveArgs>();
  CLI::App* cmd = robot.add_subcommand(
      "move",
      "Move a Franka's TCP on a straight line to a pose through the safety layer and libfranka; prints "
      "the reached error, tracking error; exit 1 on a libfranka error or if not within 1 mm");
  cmd->add_option("--backend", a->backend, "franka (the simulated arm is driven by tts run)")->required();
  cmd->add_option("--robot-ip", a->robot_ip, "robot (or emulator) address")->required();
  cmd->add_option("--to", a->to, "x,y,z,qw,qx,qy,qz in the base frame (m; unit quaternion)")->required();
  cmd->add_option("--speed", a->speed, "TCP speed, m/s")->capture_default_str()->check(FiniteRange(0.01, 0.5));
  cmd->add_option("--safety", a->safety, "safety limits YAML (default: robots/safety/panda_safety.yaml)");
  cmd->add_flag("!--no-realtime", a->realtime, "let libfranka run without a real-time kernel (the emulator)");
  cmd->callback([a] {
    if (a->backend != "franka") throw UsageError("robot move: --backend: expected 'franka', got '" + a->backend + "'");
    const std::vector<double> v = ParseNumberList(a->to, 7, "--to");
    const Eigen::Quaterniond quat(v[3], v[4], v[5], v[6]);
    if (std::abs(quat.norm() - 1.0) > 1e-3)
      throw UsageError("--to: the quaternion (qw,qx,qy,qz) must have unit length, it has " +
                       std::to_string(quat.norm()));
    Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
    target.translation() << v[0], v[1], v[2];
    target.linear() = quat.normalized().toRotationMatrix();
    const robots::SafetyLimits limits =
        a->safety.empty() ? robots::PandaSafetyLimits() : robots::LoadSafetyLimits(a->safety);

    robots::FrankaBackendOptions options;
    options.robot_ip = a->robot_ip;
    options.enforce_realtime = a->realtime;
    if (!a->realtime) {  // see FrankaBackendOptions: stale q_d on a machine without real time
      options.libfranka_rate_limit = false;
      options.libfranka_cutoff_hz = 1000.0;
    }
    constexpr double kRate = 15.0;
    robots::FrankaBackend franka(options, PandaIk(), limits);
    robots::SafeBackend safe(&franka, PandaIk(), limits, 1.0 / kRate);
    const Eigen::Isometry3d from = safe.ReadState().base_T_tcp;
    double tracking = 0;
    auto next = std::chrono::steady_clock::now();
    for (const Eigen::Isometry3d& p : robots::StraightTcpPath(from, target, a->speed, 0.5, kRate)) {
      safe.CommandTcp(p);
      next += std::chrono::microseconds(static_cast<int64_t>(1e6 / kRate));
      std::this_thread::sleep_until(next);
      tracking = std::max(tracking, (safe.ReadState().base_T_tcp.translation() - p.translation()).norm());
      if (!franka.running()) break;
    }
    for (int k = 0; k < 500 && franka.running() && !franka.Settled(); ++k)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    for (const robots::SafetyEvent& e : safe.TakeEvents())
      std::cout << "safety: " << e.kind << ": " << e.detail << "\n";
    if (!franka.error().empty()) throw std::runtime_error("robot move: libfranka: " + franka.error());
    const Eigen::Isometry3d reached = safe.ReadState().base_T_tcp;
    const double error = (reached.translation() - target.translation()).norm();
    const double angle = Eigen::AngleAxisd(reached.linear().transpose() * target.linear()).angle();
    std::printf("reached: error %.3f mm, %.5f rad; tracking error up to %.1f mm\n", error * 1e3, angle, tracking * 1e3);
    if (error > 1e-3 || angle > 0.01) throw std::runtime_error("robot move: the pose was not reached within 1 mm");
  });
}

}  // namespace tts::cli
