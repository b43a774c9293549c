#pragma once
// Item 3c, the learned verifier behind a LibTorch-free interface: a heavier pairwise classifier
// than the LTP, on a 64x64 crop of the pair's union box in both views (masked RGB, the two
// masks, relative depth): a 4-layer stride-2 CNN per view (shared weights) keeping a 2x2
// spatial grid (above/below matters), then an MLP over both views' features, the two
// instances' geometry and its difference, their kinds and the gripper's opening, giving logits
// over R masked to the pair's feasible relations. Trained on the same @annotated demos as the
// LTP. Implementation: verifier_torch.cc.

#include <memory>
#include <string>
#include <vector>

#include "controllers/tts/learning/checkpoint_meta.h"
#include "controllers/tts/relation/verifier.h"
#include "controllers/tts/relation/verifier_config.h"

namespace tts::relation {

struct VerifierExample {
  VerifierInput input;
  int code = 0;  // the true relation
  int demo = 0;  // which demo it came from (split by demo)
};

class LearnedVerifier : public RelationVerifier {
 public:
  // A freshly initialised model (weights from `seed`).
  static std::unique_ptr<LearnedVerifier> Create(const VerifierConfig& config, uint64_t seed);
  // A trained one. Throws std::runtime_error naming the file when it is not a verifier checkpoint
  // or its input shape differs from `expected` (when given).
  static std::unique_ptr<LearnedVerifier> Load(const std::string& checkpoint_path,
                                               const VerifierFeatureConfig* expected = nullptr);

  // Logits |R| per pair (infeasible entries kInfeasibleLogit, ltp_model.h). Throws
  // std::invalid_argument if an input's crop size is not the model's.
  virtual std::vector<std::vector<float>> Logits(const std::vector<VerifierInput>& pairs) = 0;
  virtual const VerifierConfig& config() const = 0;
  virtual const learning::CheckpointMeta& meta() const = 0;
  virtual int64_t num_parameters() const = 0;
  // Overrides the config's modelled latency (e.g. `--verifier-call-s`).
  virtual void set_modelled_call_s(double seconds) = 0;
};

struct VerifierTrainResult {
  int64_t steps = 0;
  double samples_per_s = 0;
  double val_accuracy = 0;
  bool resumed = false;
};

// As TrainLtp: OUT/checkpoint.pt (resumable), OUT/verifier.pt (weights and metadata), curves.
VerifierTrainResult TrainVerifier(const VerifierConfig& config, const std::vector<VerifierExample>& train,
                                  const std::vector<VerifierExample>& val, const std::string& commit,
                                  const std::string& out_dir, int64_t stop_after_steps = 0);

// The hash TrainVerifier records: of the examples' inputs, labels and demo ids, in order.
std::string HashVerifierExamples(const std::vector<VerifierExample>& train, const std::vector<VerifierExample>& val);

}  // namespace tts::relation
