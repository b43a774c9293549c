#pragma once
// When the `tts` controller stops following the policy to look again for what the subgoal needs
// (tts.yaml look_again_s; the looking itself, the start pose and the scan, is the controller's):
//  - a look starts once it has been lost for `look_steps` steps, counted since it was last seen
//    for half of that on end: a flicker does not start the count again (dpp_perturbed seed
//    7107, a development seed: a melon put back under the arm showed a corner every few steps,
//    and for 145 s the policy turned between it and the TCP, never looking again);
//  - a look ends once it has been seen for half of `look_steps` on end (over what it looks for,
//    perception flickers as the arm moves).
// Reads only whether perception finds it, step by step.

namespace tts::policy {

class LookTimer {
 public:
  // look_steps: look_again_s in control steps (0: never look).
  explicit LookTimer(long look_steps = 0) : look_steps_(look_steps) {}

  // This step: whether it is lost. Returns whether to look this step.
  bool Step(bool lost);
  bool looking() const { return looking_; }
  // Whether the look began at this step (for its event).
  bool started() const { return started_; }

 private:
  long HalfSteps() const;

  long look_steps_;
  long missing_ = 0;  // steps lost since last seen for HalfSteps() on end
  long found_ = 0;    // steps seen on end
  bool looking_ = false;
  bool started_ = false;
};

}  // namespace tts::policy
