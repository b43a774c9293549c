#pragma once
// An episode on a robot that lives in real time (a Franka, or the FCI emulator through
// libfranka): the controller is stepped at its control rate on the wall clock, its actions go
// through the ActionApplier into the safety layer and on to the backend, as in simulation; no
// simulator, no ground truth, no success check (nothing here knows the scene). The safety
// layer's watchdog and state check run once per control period in this loop. The run ends
// after `duration_s`, when the controller declares failure, or when `backend_error` reports an
// error (a libfranka exception).
//
// Cameras: `cameras` (real ones, harness/sensors/video_cameras.h) fill the observations' views
// every step, RGB only; without them observations carry no views, and the caller (tts run)
// refuses controllers whose specs need cameras.

#include <cstdint>
#include <functional>
#include <string>

#include "controllers/controller.h"
#include "robots/camera_source.h"
#include "robots/safety/safe_backend.h"

namespace tts::episode {

struct WallClockRunOptions {
  double duration_s = 60.0;
  std::string instruction;
  uint64_t seed = 0;
  std::string trace_path;  // JSON lines, one per control step and one per safety event; "" for none
  // Non-empty: the backend has failed (why); the run ends.
  std::function<std::string()> backend_error;
  // True: the user asked to stop (Ctrl-C); the run ends.
  std::function<bool()> interrupted;
  robots::CameraSource* cameras = nullptr;  // none: no views
  // Called after every control step (videos).
  std::function<void(const controllers::Observation&, const controllers::StepReport&)> on_step;
};

struct WallClockRunResult {
  int steps = 0;
  int late_steps = 0;               // control periods the loop overran (Step took too long)
  double max_tracking_error_m = 0;  // measured TCP vs the previous step's target
  int ik_failures = 0;
  int gripper_commands = 0;
  int safety_events = 0;
  double wall_time_s = 0;
  std::string ended_by;  // "duration", "interrupted", "controller: ...", "backend: ..."
};

WallClockRunResult RunOnWallClock(controllers::Controller* controller, robots::SafeBackend* backend,
                                  const WallClockRunOptions& options);

}  // namespace tts::episode
