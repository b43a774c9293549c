#pragma once
// The LTP's config: input features, network sizes, training data and training settings, read
// from the YAML a checkpoint also stores whole (controllers/configs/ltp.yaml is the default).

#include <string>
#include <vector>

#include "common/config/yaml_config.h"
#include "controllers/tts/learning/train_options.h"
#include "controllers/tts/relation/ltp_input.h"

namespace tts::relation {

struct LtpNetworkConfig {
  int width = 128;  // token width d
  int layers = 4;   // Transformer encoder layers
  int heads = 4;
  int feedforward = 256;
  double dropout = 0.1;
  int cnn_channels = 32;  // the crop CNN's last width (its feature size per view)
};

struct LtpDataConfig {
  std::vector<std::string> files;  // datasets; relative paths against --data-dir
  int stride = 3;                  // every stride-th frame of a demo is an example
  int validation_demos = 1;        // per file: the last annotated demos held out for validation
  // Each training frame that perceives a pan also trains mirrored: the pans' nouns swapped, the
  // scale's lower and higher with them (harness/learn/pan_mirror.h). Validation frames never.
  bool mirror_pans = false;
};

struct LtpConfig {
  std::string yaml;  // the text it was read from
  LtpFeatureConfig features;
  LtpNetworkConfig network;
  LtpDataConfig data;
  learning::TrainOptions training;
};

// Throws config::ConfigError naming the file and key.
LtpConfig LtpConfigFromYaml(const std::string& text, const std::string& source);
// The `data` section (files, stride, validation_demos, mirror_pans), shared with the verifier's config.
LtpDataConfig LtpDataConfigFromNode(const config::ConfigNode& node);
LtpConfig LoadLtpConfig(const std::string& path);

}  // namespace tts::relation
