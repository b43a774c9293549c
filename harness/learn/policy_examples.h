#pragma once
// Action Policy examples from the robot demos (issue 13 item 1): every stride-th frame of a demo
// goes through the perception stand-in, the Track Predictor (the prior of both views, seeded in
// the subgoal's masks as the controller seeds it) and the policy's featurizer; its target is
// the demo's commanded actions at that frame and the chunk-1 after it (output: chunk), or the
// commanded action at its next waypoint (output: waypoint; waypoint_labels.h). The subgoal a frame
// pursues is the next actionable change (planner::IsActionable: what the planner issues) at or
// after it. Where changes come from:
//  - demos with @annotated: their recorded transitions (the labels a learner may use);
//  - the others: the trained relation predictor run over the demo (only_ltp, a check every 5
//    frames, as in the loop): its accepted changes. Their true labels are only read to report
//    how often the two agree.
// Frames after a demo's last actionable change (the final release and retreat) pursue that last
// change still: the controller keeps it once the plan has no next subgoal. Split by demo: the
// last validation_demos demos of each file validate, the others train.

#include <optional>
#include <string>
#include <vector>

#include "controllers/tts/policy/policy_model.h"
#include "harness/dataset/dataset_reader.h"

namespace tts::learn {

// A subgoal change: from frame `frame` on, (subject, to, object) holds.
struct SubgoalChange {
  int frame = 0;
  policy::SubgoalSpec spec;
};

// The per-frame subgoal from a list of changes (ordered by frame): frame f pursues the first
// change with frame >= f, or the last change after it; none without changes.
std::vector<std::optional<policy::SubgoalSpec>> SubgoalPerFrame(const std::vector<SubgoalChange>& changes,
                                                                int num_samples);

struct PolicyTrainingData {
  std::vector<policy::PolicyExample> train, val;
  int train_demos = 0, val_demos = 0;
  // Over the demos labelled by the relation predictor: frames whose subgoal equals the one the
  // true labels give (reported, never trained on).
  long label_frames = 0, label_frames_agree = 0;
  // Per example with x perceived: the xy distance of x's estimated top centre
  // (perception/object_estimate.h) from its true position (reported, never trained on).
  std::vector<double> estimate_xy_error_m;
  std::vector<double> estimate_yaw_error_rad;  // the sides' yaw against x's, modulo 90 degrees
  std::vector<std::string> summary;  // one line per file
};

// The train and validation examples of `files` (robot datasets). `data_dir` resolves relative
// file names. max_demos > 0 reads only that many demos per file (quick runs and tests). Throws
// std::runtime_error naming the file for a dataset without actions (not a robot dataset).
PolicyTrainingData LoadPolicyTrainingData(const policy::PolicyConfig& config, const std::vector<std::string>& files,
                                          int max_demos = 0);

}  // namespace tts::learn
