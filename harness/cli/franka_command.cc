#include "harness/cli/franka_command.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <thread>

#include "common/config/data_path.h"
#include "harness/cli/cli_support.h"
#include "harness/cli/cli_validators.h"
#include "harness/cli/eval_command.h"
#include "harness/episode/video_recorder.h"
#include "harness/episode/wall_clock_runner.h"
#include "harness/franka/emulated_rig_arm.h"
#include "harness/sensors/video_cameras.h"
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
  std::vector<std::string> to;
  std::string safety;
  double speed = 0.1;
  bool realtime = true;
};

struct GripperArgs {
  std::string backend;
  std::string robot_ip;
  double move = -1;
  double grasp = -1;
  double speed = 0.05;
  double force = 40;
  double epsilon = 0.005;
  bool read = false;
  bool realtime = true;
};

robots::FrankaBackendOptions BackendOptions(const std::string& ip, bool realtime) {
  robots::FrankaBackendOptions options;
  options.robot_ip = ip;
  options.enforce_realtime = realtime;
  if (!realtime) {  // see FrankaBackendOptions: stale q_d on a machine without real time
    options.libfranka_rate_limit = false;
    options.libfranka_cutoff_hz = 1000.0;
  }
  return options;
}

robots::SafetyLimits Limits(const std::string& safety) {
  return safety.empty() ? robots::PandaSafetyLimits() : robots::LoadSafetyLimits(safety);
}

Eigen::Isometry3d ParsePose(const std::string& text) {
  const std::vector<double> v = ParseNumberList(text, 7, "--to");
  const Eigen::Quaterniond quat(v[3], v[4], v[5], v[6]);
  if (std::abs(quat.norm() - 1.0) > 1e-3)
    throw UsageError("--to " + text + ": the quaternion (qw,qx,qy,qz) must have unit length, it has " +
                     std::to_string(quat.norm()));
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  target.translation() << v[0], v[1], v[2];
  target.linear() = quat.normalized().toRotationMatrix();
  return target;
}

// What the robot's states said about the packets: libfranka's control_command_success_rate.
void PrintLinkStats(const robots::FrankaBackend& franka) {
  std::printf(
      "link: %llu robot states, lowest control_command_success_rate %.3f (%.1f%% of the last 100 commands "
      "lost at worst)\n",
      static_cast<unsigned long long>(franka.states_read()), franka.min_command_success_rate(),
      100.0 * (1.0 - franka.min_command_success_rate()));
}

// tts run --backend franka (eval_command.h).
void RunOnFranka(const HardwareRunRequest& r) {
  const robots::SafetyLimits limits = Limits(r.safety);
  const double period = 1.0 / r.controller->specs().control_rate_hz;
  robots::FrankaBackend franka(BackendOptions(r.robot_ip, r.realtime), PandaIk(), limits);
  robots::SafeBackend safe(&franka, PandaIk(), limits, period);
  episode::WallClockRunOptions o;
  o.duration_s = r.duration_s;
  o.instruction = r.instruction;
  o.seed = r.seed;
  o.trace_path = r.trace;
  o.backend_error = [&franka] { return franka.error(); };
  o.interrupted = [] { return g_interrupted.load(); };
  // Cameras on the hand (or a link) are posed by the forward kinematics of the measured joints.
  std::unique_ptr<sensors::VideoCameras> cameras;
  std::unique_ptr<episode::VideoRecorder> video;
  std::map<std::string, robots::KinematicChain> chains;
  if (!r.cameras.empty()) {
    const robots::RobotDescription panda =
        robots::LoadUrdfFile(config::ResolveDataPath("robots/franka_panda/panda.urdf"));
    cameras = std::make_unique<sensors::VideoCameras>(
        sensors::LoadVideoCameraRig(r.cameras), [&franka, &chains, panda](const std::string& mount) {
          const std::string link = mount == robots::kHandMount ? "panda_hand" : mount;
          auto it = chains.find(link);
          if (it == chains.end()) it = chains.emplace(link, robots::KinematicChain(panda, "panda_link0", link)).first;
          return it->second.FK(franka.ReadState().q);
        });
    o.cameras = cameras.get();
    if (!r.video.empty()) {
      video = std::make_unique<episode::VideoRecorder>(r.video, r.controller->specs().control_rate_hz);
      o.on_step = [&video](const controllers::Observation& obs, const controllers::StepReport& report) {
        episode::FrameOverlay overlay;
        overlay.t_s = obs.t_s;
        overlay.events = report.events;
        video->Add(obs.views, overlay);
      };
    }
  }
  std::signal(SIGINT, [](int) { g_interrupted = true; });
  std::signal(SIGTERM, [](int) { g_interrupted = true; });
  const episode::WallClockRunResult result = episode::RunOnWallClock(r.controller, &safe, o);
  std::printf(
      "run on %s: %s after %d steps in %.1f s (%d late), tracking error up to %.1f mm, %d gripper commands, "
      "%d IK failures, %d safety events\n",
      r.robot_ip.c_str(), result.ended_by.c_str(), result.steps, result.wall_time_s, result.late_steps,
      result.max_tracking_error_m * 1e3, result.gripper_commands, result.ik_failures, result.safety_events);
  PrintLinkStats(franka);
  if (video) std::printf("video: %s (%d frames)\n", r.video.c_str(), video->frames());
  std::printf("libfranka exceptions: %d%s%s\n", franka.error().empty() ? 0 : 1, franka.error().empty() ? "" : ": ",
              franka.error().c_str());
  if (!franka.gripper_error().empty()) std::printf("gripper: %s\n", franka.gripper_error().c_str());
  if (!franka.error().empty()) throw std::runtime_error("run: libfranka: " + franka.error());
}

}  // namespace

void AddFrankaEmulatorCommand(CLI::App& app) {
  auto a = std::make_shared<EmulatorArgs>();
  CLI::App* cmd = app.add_subcommand(
      "franka-emulator",
      "Emulate a Franka Panda's FCI robot service (TCP 1337 + 1 kHz UDP) on a scene's simulated arm, "
      "and its gripper service (TCP 1338), for libfranka to connect to; joint-position motions only");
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
    std::printf("franka emulator: research interface %d on %s:%d, gripper interface %d on port %d (scene %s)\n",
                robots::FciEmulatorServer::BuiltVersion(), a->host.c_str(), emulator.port(),
                robots::FciEmulatorServer::BuiltGripperVersion(), emulator.gripper_port(), scene_path.c_str());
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
    std::printf("franka emulator: %llu gripper commands; objects at exit (name x y z, m):\n%s",
                static_cast<unsigned long long>(s.gripper_commands), arm.ObjectsReport().c_str());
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
  cmd->add_option("--to", a->to,
                  "x,y,z,qw,qx,qy,qz in the base frame (m; unit quaternion); repeat for several poses, in order")
      ->required()
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cmd->add_option("--speed", a->speed, "TCP speed, m/s")->capture_default_str()->check(FiniteRange(0.01, 0.5));
  cmd->add_option("--safety", a->safety, "safety limits YAML (default: robots/safety/panda_safety.yaml)");
  cmd->add_flag("!--no-realtime", a->realtime, "let libfranka run without a real-time kernel (the emulator)");
  cmd->callback([a] {
    if (a->backend != "franka") throw UsageError("robot move: --backend: expected 'franka', got '" + a->backend + "'");
    std::vector<Eigen::Isometry3d> targets;
    for (const std::string& t : a->to) targets.push_back(ParsePose(t));
    const robots::SafetyLimits limits = Limits(a->safety);
    constexpr double kRate = 15.0;
    robots::FrankaBackend franka(BackendOptions(a->robot_ip, a->realtime), PandaIk(), limits);
    robots::SafeBackend safe(&franka, PandaIk(), limits, 1.0 / kRate);
    double worst = 0;
    std::string failed;
    for (size_t i = 0; i < targets.size() && failed.empty(); ++i) {
      const Eigen::Isometry3d& target = targets[i];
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
      if (!franka.error().empty()) {
        failed = "libfranka: " + franka.error();
        break;
      }
      const Eigen::Isometry3d reached = safe.ReadState().base_T_tcp;
      const double error = (reached.translation() - target.translation()).norm();
      const double angle = Eigen::AngleAxisd(reached.linear().transpose() * target.linear()).angle();
      worst = std::max(worst, error);
      std::printf("pose %zu (%s) reached: error %.3f mm, %.5f rad; tracking error up to %.1f mm\n", i + 1,
                  a->to[i].c_str(), error * 1e3, angle, tracking * 1e3);
      if (error > 1e-3 || angle > 0.01) failed = "pose " + std::to_string(i + 1) + " was not reached within 1 mm";
    }
    PrintLinkStats(franka);
    std::printf("libfranka exceptions: %d\n", franka.error().empty() ? 0 : 1);
    if (!failed.empty()) throw std::runtime_error("robot move: " + failed);
  });
}

void AddRobotGripperCommand(CLI::App& robot) {
  auto a = std::make_shared<GripperArgs>();
  CLI::App* cmd = robot.add_subcommand(
      "gripper",
      "Move or grasp with a Franka Hand through libfranka (franka::Gripper); prints the width and whether it "
      "grasps; exit 1 on a gripper error or a grasp that holds nothing");
  cmd->add_option("--backend", a->backend, "franka")->required();
  cmd->add_option("--robot-ip", a->robot_ip, "robot (or emulator) address")->required();
  auto* move = cmd->add_option("--move", a->move, "open or close to this width (m)")->check(FiniteRange(0.0, 0.08));
  auto* grasp = cmd->add_option("--grasp", a->grasp, "grasp an object this wide (m)")->check(FiniteRange(0.0, 0.08));
  auto* read = cmd->add_flag("--read", a->read, "only print the gripper's state");
  move->excludes(grasp)->excludes(read);
  grasp->excludes(read);
  cmd->add_option("--speed", a->speed, "finger speed, m/s")->capture_default_str()->check(FiniteRange(0.001, 0.1));
  cmd->add_option("--force", a->force, "grasp force, N")->capture_default_str()->check(FiniteRange(0.0, 70.0));
  cmd->add_option("--epsilon", a->epsilon, "grasp tolerance either side of the width, m")
      ->capture_default_str()
      ->check(FiniteRange(0.0, 0.08));
  // The backend holds the arm in its 1 kHz loop while the hand works.
  cmd->add_flag("!--no-realtime", a->realtime, "let libfranka run without a real-time kernel (the emulator)");
  cmd->callback([a] {
    if (a->backend != "franka")
      throw UsageError("robot gripper: --backend: expected 'franka', got '" + a->backend + "'");
    if (a->move < 0 && a->grasp < 0 && !a->read) throw UsageError("robot gripper: give --move, --grasp or --read");
    robots::FrankaBackend franka(BackendOptions(a->robot_ip, a->realtime), PandaIk(), robots::PandaSafetyLimits());
    if (a->move >= 0) franka.GripperMove(a->move, a->speed);
    if (a->grasp >= 0) franka.GripperGrasp(a->grasp, a->speed, a->force, a->epsilon, a->epsilon);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    for (int k = 0; k < 1000 && franka.ReadState().gripper_busy; ++k)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    const robots::RobotState s = franka.ReadState();
    std::printf("gripper: width %.2f mm, grasped %s\n", s.gripper_width_m * 1e3, s.grasp_detected ? "yes" : "no");
    if (!franka.gripper_error().empty())
      throw std::runtime_error("robot gripper: libfranka: " + franka.gripper_error());
    if (s.gripper_busy) throw std::runtime_error("robot gripper: still busy after 10 s");
    if (a->grasp >= 0 && !s.grasp_detected) throw std::runtime_error("robot gripper: the grasp holds nothing");
  });
}

void RegisterFrankaRunner() { SetHardwareRunner(RunOnFranka); }

}  // namespace tts::cli
