#pragma once
// Settings of a training run, shared by every model's `tts train` (the `training:` map of its
// config). Plain data; learning/train_loop_torch.h runs them.

#include <cstdint>
#include <string>

#include "common/config/yaml_config.h"

namespace tts::learning {

struct TrainOptions {
  int epochs = 10;
  int batch_size = 32;
  double learning_rate = 3e-4;
  double weight_decay = 1e-4;
  uint64_t seed = 1;
  int threads = 1;            // LibTorch intra-op threads; results are reproducible per count
  int checkpoint_every = 50;  // steps; also at every epoch's end
  int log_every = 10;         // steps between progress lines and curve rows; divides checkpoint_every
};

// Reads the `training:` map (every key optional; unknown keys refused). Throws ConfigError.
TrainOptions TrainOptionsFromConfig(const config::ConfigNode& node);

}  // namespace tts::learning
