#pragma once
// The controller plug-in interface. A controller sees what a real robot would: camera frames,
// proprioception and the instruction, and answers with the action TTS emits (a TCP pose and a
// gripper width). It never gets the simulator. A privileged controller (the scripted expert)
// says so in its specs; the harness then also hands it a GroundTruth view, and every result it
// produces is marked privileged.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "common/relations/triplet.h"
#include "robots/camera_frame.h"
#include "robots/robot_backend.h"

namespace tts::controllers {

using relations::Triplet;  // subgoals, goals and relations are triplets

class GroundTruth;

struct Observation {
  double t_s = 0.0;                        // episode time
  std::vector<robots::CameraFrame> views;  // third_person, eye_in_hand
  robots::RobotState robot;
  std::string instruction;
  // The perception stand-in's grounding (ARCHITECTURE §6), filled only when the controller's
  // specs ask for segmentation: which segmentation id of the frames' instance masks is which
  // noun of the instruction and the scene (the instance names the LTP was trained on,
  // harness/learn/ltp_examples.cc LabelMapOf: "red_block", "gripper", "left_pan"). It stands
  // for Grounding-DINO + SAM2 prompted with those nouns; empty otherwise.
  std::map<uint16_t, std::string> segmentation_labels;
};

struct Action {
  Eigen::Isometry3d base_T_tcp_target = Eigen::Isometry3d::Identity();
  // Target opening (m). The harness starts a grasp (close with grasp_force_n until the pads
  // stop) when it falls clearly below the current width and a move when it rises above it.
  double gripper_width_m = 0.08;
  double grasp_force_n = 40.0;
};

// A predicted point track in one view, for videos (not written to the trace).
struct DrawnTrack {
  int view = 0;           // index into Observation::views
  int role = 0;           // 0 = on the subgoal's subject x, 1 = on its object y
  std::vector<float> uv;  // the path in that view's pixels: u0, v0, u1, v1, ... (now first)
};

// What a controller tells the harness about a step; all of it but `tracks` goes into the trace.
struct StepReport {
  std::optional<Triplet> subgoal;   // the subgoal it is now pursuing, when it changes
  std::vector<std::string> events;  // free text: "flag (a,on,b)", "verifier call", "replan"
  // Compute time the decision of this step models (e.g. a verifier call), in seconds: the
  // robot holds still and the clock advances by it.
  double compute_time_s = 0.0;
  bool declare_failure = false;  // the controller gives up (ends the episode)
  std::string failure_reason;
  std::vector<DrawnTrack> tracks;  // drawn on videos only
};

struct ControllerSpecs {
  std::string name;
  bool privileged = false;          // reads GroundTruth; results are marked
  bool needs_segmentation = false;  // camera frames carry instance masks (perception stand-in)
  // Reads the camera frames at all. `tts run --backend franka` has no cameras yet and refuses
  // a controller that needs them (docs/hardware.md).
  bool needs_cameras = true;
  // Both views, px; 0 takes the scenario's `cameras` size (a learned model asks for its own).
  int camera_width = 0;
  int camera_height = 0;
  double control_rate_hz = 15.0;
};

struct EpisodeInfo {
  std::string scenario;
  std::string instruction;
  uint64_t seed = 0;
  double time_limit_s = 0.0;
};

class Controller {
 public:
  virtual ~Controller() = default;
  Controller() = default;
  Controller(const Controller&) = delete;
  Controller& operator=(const Controller&) = delete;

  virtual ControllerSpecs specs() const = 0;
  // Starts an episode. `ground_truth` is null unless specs().privileged.
  virtual void Reset(const EpisodeInfo& episode, const GroundTruth* ground_truth) = 0;
  virtual Action Step(const Observation& observation, StepReport* report) = 0;
};

}  // namespace tts::controllers
