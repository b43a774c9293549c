#pragma once
// The Action Policy's config: network sizes, the action chunk, whether it takes the track
// prior, augmentation, training data (robot demos of the seen settings) and training settings,
// read from the YAML a checkpoint stores whole (controllers/configs/policy.yaml).

#include <string>
#include <vector>

#include "common/config/yaml_config.h"
#include "controllers/tts/learning/train_options.h"

namespace tts::policy {

struct PolicyNetworkConfig {
  int image_px = 128;  // both views, image_px x image_px
  int width = 128;     // token width
  int layers = 2;
  int heads = 4;
  int feedforward = 256;
  double dropout = 0.1;
  int chunk = 8;             // K: actions predicted per step (15 Hz)
  bool track_prior = true;   // the Track Predictor's prior as tokens and in the head
  int track_points = 32;     // per view (half on x, half on y)
  int track_horizon = 16;    // the Track Predictor's H
  // The head gives each chunk step's position as a soft choice of reference: relative to the
  // TCP, to x's perceived centroid or to y's (weights from the head; a reference not perceived
  // is left out). Off: relative to the TCP only.
  bool reference_frames = false;
  // How a view's 8x8 map of CNN features becomes its token: "flatten" (every position, 64 x 8 x
  // 8 numbers into a linear layer) or "mean" (the channels averaged over the map: appearance
  // without position, which the subgoal geometry and the track prior carry).
  std::string image_pool = "flatten";
  // What the head predicts: "chunk" (the next `chunk` commanded actions, ensembled by the
  // controller) or "waypoint" (the pose and opening the demo's motion heads for next: the end of
  // its current move or its next gripper change; chunk must be 1; the controller moves towards it
  // at a bounded speed, controllers/tts/policy/waypoint_follower.h). A waypoint's rotation is
  // relative to the TCP's (a chunk's is in the base frame). Or "anchored": that waypoint against
  // the TCP, x's top or y's top, a hard choice (policy/anchored_waypoint.h; needs
  // object_estimates, replaces reference_frames).
  std::string output = "chunk";
  // output: anchored: x and y are two classes each, a waypoint where the gripper acts and one on
  // the way (policy/anchored_waypoint.h), each with its own offset.
  bool grip_classes = false;
  // An object token from perception/object_estimate.h (where x's and y's tops are and how they
  // are turned, relative to the TCP); with reference_frames the references are those tops'
  // centres instead of the mean of the masks' pixels.
  bool object_estimates = false;
  // Which views y's estimate in that token comes from: "all_views" (the union of both, as for
  // x) or "third_person" (the static view alone when it sees y, else both). Close over y, x and
  // the hand fill the eye-in-hand view; what it still sees of y is its nearest part, and the
  // union's top follows it: over the demos' DSB frames with the weight held within 3 cm (xy) of
  // the pan, y's estimate was 52 mm (median) from the pan's centre from both views and 7 mm from
  // the third-person view alone (docs/policy.md, "y from the third-person view").
  std::string y_estimate = "all_views";
};

struct PolicyAugmentConfig {
  int shift_px = 0;            // images (and masks) shifted by up to this many px
  double proprio_noise = 0.0;  // Gaussian noise on the (scaled) proprioception and subgoal positions
};

struct PolicyDataConfig {
  std::vector<std::string> files;  // robot datasets; relative paths against --data-dir
  int stride = 2;                  // every stride-th frame of a demo is an example
  int validation_demos = 2;        // per file: the last demos validate
  // Subgoal labels of the demos without @annotated: "ltp" (the relation predictor's accepted
  // changes, the paper's recipe) or "annotated_only" (only the annotated demos are used).
  std::string labels = "ltp";
  std::string ltp_checkpoint = "controllers/checkpoints/ltp.pt";
  std::string track_checkpoint = "controllers/checkpoints/track.pt";
  // output: anchored: a waypoint within this (xy) of x's or y's perceived top is labelled
  // against it (policy/anchored_waypoint.h).
  double anchor_radius_m = 0.04;
};

struct PolicyConfig {
  std::string yaml;  // the text it was read from
  PolicyNetworkConfig network;
  PolicyAugmentConfig augment;
  PolicyDataConfig data;
  learning::TrainOptions training;
};

// Throws config::ConfigError naming the file and key.
PolicyConfig PolicyConfigFromYaml(const std::string& text, const std::string& source);
PolicyConfig LoadPolicyConfig(const std::string& path);
// What a checkpoint's weights depend on, compared when loading.
std::vector<int64_t> PolicyInputShape(const PolicyNetworkConfig& n);

}  // namespace tts::policy
