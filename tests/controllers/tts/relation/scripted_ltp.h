#pragma once
// An LTP for monitor tests: its argmax for (red_block, blue_block) follows a script, one entry
// per call on an input where both are perceived; every other pair's logits are 0 (argmax: its
// first feasible relation).

#include <deque>
#include <string>
#include <vector>

#include "common/relations/vocabulary.h"
#include "controllers/tts/relation/ltp_model.h"

namespace tts::relation::testing {

class ScriptedLtp final : public LtpPredictor {
 public:
  explicit ScriptedLtp(std::deque<std::string> script) : script_(std::move(script)) {}
  std::vector<float> Logits(const LtpInput& input) override {
    const int n = input.size(), R = static_cast<int>(relations::Vocabulary().size());
    std::vector<float> logits(static_cast<size_t>(n) * n * R, 0.f);
    const int i = input.index_of("red_block"), j = input.index_of("blue_block");
    if (i < 0 || j < 0) return logits;
    logits[(static_cast<size_t>(i) * n + j) * R + relations::Code(script_.front())] = 5.f;
    script_.pop_front();
    return logits;
  }
  const LtpConfig& config() const override { return config_; }
  const learning::CheckpointMeta& meta() const override { return meta_; }
  int64_t num_parameters() const override { return 0; }

 private:
  std::deque<std::string> script_;
  LtpConfig config_;
  learning::CheckpointMeta meta_;
};

}  // namespace tts::relation::testing
