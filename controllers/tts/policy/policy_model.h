#pragma once
// The Action Policy behind a LibTorch-free interface (issue 13; paper Sec. IV-C): a
// Transformer over one token per view (a small CNN over the image and the masks of x and y), a
// proprioception token, a triplet-transition token (r -> r' and the geometry of x's and y's
// masks), one track-prior token per view (the Track Predictor's displacements) and a learnable
// action token; the action token's output is fused with the track tokens again and an MLP head
// gives an action chunk (policy_input.h). L2 loss. Implementation: policy_torch.cc.

#include <memory>
#include <string>
#include <vector>

#include "controllers/tts/learning/checkpoint_meta.h"
#include "controllers/tts/policy/anchored_waypoint.h"
#include "controllers/tts/policy/policy_config.h"
#include "controllers/tts/policy/policy_input.h"

namespace tts::policy {

// Numbers per chunk step of a target and of Predict's output: kActionSize (EncodeAction), or with
// output: anchored kAnchoredSize (EncodeAnchored).
inline int StepSize(const PolicyNetworkConfig& n) { return n.output == "anchored" ? kAnchoredSize : kActionSize; }

struct PolicyExample {
  PolicyInput input;
  std::vector<float> target;  // chunk x StepSize (relative to the TCP at the frame)
  int demo = 0;               // global demo id (split by demo)
  int frame = 0;
};

class ActionPolicy {
 public:
  virtual ~ActionPolicy() = default;
  static std::unique_ptr<ActionPolicy> Create(const PolicyConfig& config, uint64_t seed);
  // Throws std::runtime_error naming the file when it is not a policy checkpoint.
  static std::unique_ptr<ActionPolicy> Load(const std::string& checkpoint_path);

  // chunk x StepSize numbers (decode each step with DecodeAction or DecodeAnchored). Throws
  // std::invalid_argument on inputs of the wrong size.
  virtual std::vector<float> Predict(const PolicyInput& input) = 0;
  virtual const PolicyConfig& config() const = 0;
  virtual const learning::CheckpointMeta& meta() const = 0;
  virtual int64_t num_parameters() const = 0;
};

struct PolicyTrainResult {
  int64_t steps = 0;
  double samples_per_s = 0;
  double val_loss = 0;
  double val_position_error_m = 0;  // first chunk step, mean over validation examples
  bool resumed = false;
};

// Trains on `train` (validation on `val`), checkpointing into out_dir (learning/train_loop_
// torch.h: resumable, deterministic per seed and thread count). Writes OUT/checkpoint.pt,
// OUT/policy.pt, OUT/curves.csv/.png.
PolicyTrainResult TrainPolicy(const PolicyConfig& config, const std::vector<PolicyExample>& train,
                              const std::vector<PolicyExample>& val, const std::string& data_hash,
                              const std::string& commit, const std::string& out_dir, int64_t stop_after_steps = 0);

std::string HashPolicyExamples(const std::vector<PolicyExample>& train, const std::vector<PolicyExample>& val);

}  // namespace tts::policy
