#pragma once
#include <cstdint>
#include <functional>
#include <string>

#include <CLI/CLI.hpp>

#include "controllers/registry.h"

namespace tts::cli {
// `tts eval`, `tts report`, `tts run`: evaluate controllers and tabulate the results.
void AddEvalCommands(CLI::App& app);

// `tts run --backend franka`: what the run asks of the hardware path. The controller has been
// made and checked (not privileged, no masks, cameras only if given); the runner connects and
// runs it.
struct HardwareRunRequest {
  std::string robot_ip;
  bool realtime = true;
  std::string safety;  // limits YAML, "" for the default
  std::string instruction;
  double duration_s = 60.0;
  uint64_t seed = 0;
  std::string trace;
  std::string cameras;  // camera file (harness/sensors/video_cameras.h), "" for none
  std::string video;    // with cameras: a video of the views
  controllers::Controller* controller = nullptr;
};
using HardwareRunner = std::function<void(const HardwareRunRequest&)>;
// Set by the franka commands (built only with libfranka); without one, --backend franka is
// refused with a message saying so.
void SetHardwareRunner(HardwareRunner runner);
}  // namespace tts::cli
