#pragma once
// The Track Predictor's config: network sizes, conditioning (the triplet, or the instruction
// for the language-conditioned ATM baseline), auxiliary losses, training data and training
// settings, read from the YAML a checkpoint stores whole (controllers/configs/track.yaml).

#include <string>
#include <vector>

#include "common/config/yaml_config.h"
#include "controllers/tts/learning/train_options.h"

namespace tts::track {

enum class Conditioning { kTriplet, kLanguage };

struct TrackNetworkConfig {
  int image_px = 128;  // input images are image_px x image_px
  int patch_px = 16;   // image patch tokens: (image_px / patch_px)^2
  int width = 128;     // token width d
  int layers = 2;
  int heads = 4;
  int feedforward = 256;
  double dropout = 0.0;
  int horizon = 16;     // H: steps predicted (15 Hz)
  int max_points = 32;  // Q per view (up to 16 per instance in the default data)
  Conditioning conditioning = Conditioning::kTriplet;
  int vocabulary_buckets = 256;  // language: hashed words
  // The points' last-step motion as an input, and the predicted displacement taken as a
  // residual on constant velocity (off: the image and the conditioning alone, as in ATM).
  bool velocity_input = true;
};

struct TrackAuxConfig {
  double patch_mask_ratio = 0.25;      // fraction of image patches hidden during training
  double reconstruction_weight = 0.0;  // masked patch reconstruction loss (0 = off)
  double relation_weight = 0.0;        // r' classified from the predicted tracks (0 = off)
};

struct TrackAugmentConfig {
  double colour_jitter = 0.0;  // brightness and contrast scaled by 1 +- this, per example
  int shift_px = 0;            // image, masks and points shifted by up to this many px
};

struct TrackDataConfig {
  std::vector<std::string> files;  // datasets; relative paths against --data-dir
  int stride = 8;                  // every stride-th frame of a segment is an example
  int test_every = 5;              // demos with index % test_every == test_every-1 are held out for eval
  int validation_demos = 1;        // per file: the last non-test demos validate
  std::string source = "gt";       // "gt" ground-truth tracks | "lk" the image tracker's
};

struct TrackConfig {
  std::string yaml;  // the text it was read from
  TrackNetworkConfig network;
  TrackAuxConfig aux;
  TrackAugmentConfig augment;
  TrackDataConfig data;
  learning::TrainOptions training;
};

std::string ToString(Conditioning c);
// Throws config::ConfigError naming the file and key.
TrackConfig TrackConfigFromYaml(const std::string& text, const std::string& source);
TrackConfig LoadTrackConfig(const std::string& path);
// The model name a checkpoint of this config carries: "track" or "track_language".
std::string ModelName(const TrackConfig& c);
// What a checkpoint's weights depend on, compared when loading.
std::vector<int64_t> TrackInputShape(const TrackNetworkConfig& n);

}  // namespace tts::track
