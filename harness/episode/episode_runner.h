#pragma once
// Runs one episode: a scenario's task instance, a controller, the simulated robot and
// cameras, on one discrete-event clock (harness/episode/event_queue.h). Writes the trace as
// it goes and returns the result record. A failed episode is a result; an exception inside
// the controller or the physics is caught and recorded as an error, never a success.

#include <functional>
#include <string>
#include <vector>

#include "controllers/controller.h"
#include "metrics/result_record.h"
#include "scenarios/scenario_spec.h"

namespace tts::episode {

struct FrameOverlay {
  double t_s = 0.0;
  std::string subgoal;  // the controller's current subgoal, as reported
  std::vector<std::string> perturbations;  // those of this control step
};

struct RunOptions {
  std::string trace_path;  // empty: no trace
  // Called after every control step with the frames the controller saw (for videos).
  std::function<void(const std::vector<robots::CameraFrame>&, const FrameOverlay&)> on_frames;
  int episode_index = 0;
  std::string controller_config_path;  // recorded in the resolved config
};

metrics::ResultRecord RunEpisode(const scenarios::ScenarioSpec& scenario, uint64_t seed,
                                 controllers::Controller* controller, const RunOptions& options);

}  // namespace tts::episode
