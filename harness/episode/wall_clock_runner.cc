#include "harness/episode/wall_clock_runner.h"

#include <chrono>
#include <fstream>
#include <stdexcept>
#include <thread>

#include <nlohmann/json.hpp>

#include "harness/episode/action_applier.h"

namespace tts::episode {
namespace {

nlohmann::json Xyz(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }

}  // namespace

WallClockRunResult RunOnWallClock(controllers::Controller* controller, robots::SafeBackend* backend,
                                  const WallClockRunOptions& options) {
  const controllers::ControllerSpecs specs = controller->specs();
  std::ofstream trace;
  if (!options.trace_path.empty()) {
    trace.open(options.trace_path);
    if (!trace) throw std::runtime_error(options.trace_path + ": cannot write the trace");
  }
  controllers::EpisodeInfo info;
  info.scenario = "(hardware)";
  info.instruction = options.instruction;
  info.seed = options.seed;
  info.time_limit_s = options.duration_s;
  controller->Reset(info, nullptr);
  ActionApplier applier(backend);

  WallClockRunResult result;
  const auto period = std::chrono::duration<double>(1.0 / specs.control_rate_hz);
  const auto start = std::chrono::steady_clock::now();
  auto next = start;
  bool has_target = false;
  Eigen::Vector3d last_target = Eigen::Vector3d::Zero();
  while (true) {
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (t >= options.duration_s) {
      result.ended_by = "duration";
      break;
    }
    if (options.interrupted && options.interrupted()) {
      result.ended_by = "interrupted";
      break;
    }
    if (options.backend_error) {
      const std::string why = options.backend_error();
      if (!why.empty()) {
        result.ended_by = "backend: " + why;
        break;
      }
    }
    backend->CheckState();
    controllers::Observation obs;
    obs.t_s = t;
    obs.robot = backend->ReadState();
    obs.instruction = options.instruction;
    if (options.cameras) obs.views = options.cameras->Capture();
    if (has_target)
      result.max_tracking_error_m =
          std::max(result.max_tracking_error_m, (obs.robot.base_T_tcp.translation() - last_target).norm());
    controllers::StepReport report;
    const controllers::Action action = controller->Step(obs, &report);
    if (report.declare_failure) {
      result.ended_by = "controller: " + report.failure_reason;
      break;
    }
    const ApplyResult applied = applier.Apply(action);
    result.ik_failures += applied.ik_ok ? 0 : 1;
    result.gripper_commands += applied.gripper_command ? 1 : 0;
    last_target = action.base_T_tcp_target.translation();
    has_target = true;
    backend->Watchdog();
    ++result.steps;
    if (options.on_step) options.on_step(obs, report);
    if (trace) {
      nlohmann::json line = {{"type", "step"},
                             {"t", t},
                             {"tcp", Xyz(obs.robot.base_T_tcp.translation())},
                             {"target", Xyz(last_target)},
                             {"gripper_width", obs.robot.gripper_width_m},
                             {"grasp_detected", obs.robot.grasp_detected},
                             {"target_width", action.gripper_width_m}};
      if (!report.events.empty()) line["events"] = report.events;
      if (!applied.ik_ok) line["ik_failed"] = true;
      trace << line.dump() << "\n";
    }
    for (const robots::SafetyEvent& e : backend->TakeEvents()) {
      ++result.safety_events;
      if (trace)
        trace << nlohmann::json{{"type", "safety"}, {"t", t}, {"kind", e.kind}, {"detail", e.detail}}.dump() << "\n";
    }
    next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period);
    const auto now = std::chrono::steady_clock::now();
    if (now > next) {
      ++result.late_steps;
      next = now;  // no burst of catch-up steps
    }
    std::this_thread::sleep_until(next);
  }
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace tts::episode
