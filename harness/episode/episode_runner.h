#pragma once
// Runs one episode: a scenario's task instance, a controller, the simulated robot and
// cameras, on one discrete-event clock (harness/episode/event_queue.h). Writes the trace as
// it goes and returns the result record. A failed episode is a result; an exception inside
// the controller or the physics is caught and recorded as an error, never a success.

#include <functional>
#include <string>
#include <vector>

#include "controllers/controller.h"
#include "harness/rig/embodiment.h"
#include "metrics/result_record.h"
#include "scenarios/scenario_spec.h"

namespace tts::world {
class World;
}
namespace tts::scenarios {
class Task;
}

namespace tts::episode {

struct FrameOverlay {
  double t_s = 0.0;
  std::string subgoal;                     // the controller's current subgoal, as reported
  std::vector<std::string> perturbations;  // those of this control step
  std::vector<std::string> events;         // the controller's events of this control step
  std::vector<controllers::DrawnTrack> tracks;  // the controller's predicted tracks, if any
};

// What a control step saw and did, with the true state: for videos and for datasets (the
// true state is there for recording ground truth, never for a controller).
struct StepView {
  const controllers::Observation& observation;  // the frames and proprioception it saw
  const controllers::Action& action;            // its answer
  FrameOverlay overlay;
  const world::World& world;
  const scenarios::Task& task;
};

struct RunOptions {
  std::string trace_path;  // empty: no trace
  // Called after every control step (videos, datasets).
  std::function<void(const StepView&)> on_step;
  // Frames carry segmentation even if the controller does not ask for it (datasets).
  bool force_segmentation = false;
  // Both views' size in px, over the controller's and the scenario's (datasets); 0: theirs.
  int camera_width = 0;
  int camera_height = 0;
  int episode_index = 0;
  // Recorded in the resolved config: the controller's config file, its --set overrides and
  // its effective settings (controllers/registry.h, every default filled in).
  std::string controller_config_path;
  std::vector<std::string> controller_overrides;
  nlohmann::ordered_json controller_settings = nlohmann::ordered_json::object();
  // Who acts: the Panda, or the human hand (harness/rig/embodiment.h).
  rig::Embodiment embodiment = rig::Embodiment::kRobot;
  // The Panda's commands pass the safety layer (robots/safety/safe_backend.h) with the limits
  // of this file; empty: robots/safety/panda_safety.yaml. The human hand is a kinematic
  // demonstrator, not a robot: its commands go to it directly.
  std::string safety_limits_path;
};

metrics::ResultRecord RunEpisode(const scenarios::ScenarioSpec& scenario, uint64_t seed,
                                 controllers::Controller* controller, const RunOptions& options);

}  // namespace tts::episode
