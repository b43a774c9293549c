#pragma once
// Writes an episode's camera frames as a video: both views side by side, scaled up, with the
// time, the controller's current subgoal, any perturbation and the planner's latest event
// (a controller event starting "planner:", e.g. a guard violation or a replan) drawn on
// (OpenCV, MPEG-4).

#include <memory>
#include <string>
#include <vector>

#include "harness/episode/episode_runner.h"

namespace tts::episode {

class VideoRecorder {
 public:
  // Throws std::runtime_error if the file cannot be opened for writing.
  VideoRecorder(const std::string& path, double fps, int view_height_px = 360);
  ~VideoRecorder();
  void Add(const std::vector<robots::CameraFrame>& views, const FrameOverlay& overlay);
  int frames() const { return frames_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string path_;
  double fps_;
  int view_height_px_;
  int frames_ = 0;
  std::vector<std::string> recent_perturbations_;
  double perturbation_shown_until_s_ = -1.0;
  std::string recent_event_;
  double event_shown_until_s_ = -1.0;
  std::string recent_relation_event_;  // flags, verifier calls, guards
  double relation_event_shown_until_s_ = -1.0;
};

}  // namespace tts::episode
