#pragma once
// Item 3a, the LTP relation predictor behind a LibTorch-free interface: one token per perceived
// instance (a small CNN over its masked crops in both views, its box and depth geometry, its
// kind), 4 Transformer encoder layers, and 2 linear layers over each ordered pair giving
// logits over the vocabulary R, masked to the relations feasible for the pair
// (LtpInput::feasible; infeasible entries are kInfeasibleLogit). Implementation: ltp_torch.cc.

#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "controllers/tts/learning/checkpoint_meta.h"
#include "controllers/tts/relation/ltp_config.h"
#include "controllers/tts/relation/ltp_input.h"

namespace tts::relation {

inline constexpr float kInfeasibleLogit = -1e9f;

// A labelled example: an input and the true relation of some of its ordered pairs.
struct LtpLabel {
  int subject = 0, object = 0;  // indices into LtpInput::labels
  int code = 0;                 // relation code (common/relations/vocabulary.h)
};
struct LtpExample {
  LtpInput input;
  std::vector<LtpLabel> labels;
  int demo = 0;  // which demo it came from (split by demo)
};

class LtpPredictor {
 public:
  virtual ~LtpPredictor() = default;
  // A freshly initialised model (weights from `seed`).
  static std::unique_ptr<LtpPredictor> Create(const LtpConfig& config, uint64_t seed);
  // A trained one. Throws std::runtime_error naming the file when it is not an LTP checkpoint,
  // or its input shape differs from `expected_features`' (when given).
  static std::unique_ptr<LtpPredictor> Load(const std::string& checkpoint_path,
                                            const LtpFeatureConfig* expected_features = nullptr);

  // Logits N x N x |R| (row-major: subject, object, relation). Throws std::invalid_argument if
  // the input's crop size is not the model's.
  virtual std::vector<float> Logits(const LtpInput& input) = 0;
  virtual const LtpConfig& config() const = 0;
  virtual const learning::CheckpointMeta& meta() const = 0;
  virtual int64_t num_parameters() const = 0;
};

struct LtpTrainResult {
  int64_t steps = 0;
  double samples_per_s = 0;
  double val_accuracy = 0;
  bool resumed = false;
};

// Trains on `train` (validation on `val`), checkpointing into out_dir (learning/train_loop_
// torch.h: resumable, deterministic). `meta` supplies commit; data_hash is computed here.
// Writes OUT/checkpoint.pt, OUT/ltp.pt (weights and metadata only), OUT/curves.csv/.png.
LtpTrainResult TrainLtp(const LtpConfig& config, const std::vector<LtpExample>& train,
                        const std::vector<LtpExample>& val, const std::string& commit, const std::string& out_dir,
                        int64_t stop_after_steps = 0);

// LibTorch's intra-op threads for inference (training sets its own from the config).
void SetNumThreads(int threads);

// The hash TrainLtp records: of the examples' inputs, labels and demo ids, in order.
std::string HashExamples(const std::vector<LtpExample>& train, const std::vector<LtpExample>& val);

}  // namespace tts::relation
