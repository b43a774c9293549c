#include "controllers/tts/track/track_config.h"

#include "common/config/text_file.h"

namespace tts::track {

std::string ToString(Conditioning c) { return c == Conditioning::kTriplet ? "triplet" : "language"; }

TrackConfig TrackConfigFromYaml(const std::string& text, const std::string& source) {
  const auto root = config::ConfigNode::Parse(text, source);
  root.RequireOnlyKeys({"model", "network", "aux", "augment", "data", "training"});
  if (root.Has("model") && root["model"].AsString() != "track") root["model"].Fail("'track'");
  TrackConfig c;
  c.yaml = text;
  if (root.Has("network")) {
    const auto n = root["network"];
    n.RequireOnlyKeys({"image_px", "patch_px", "width", "layers", "heads", "feedforward", "dropout", "horizon",
                       "max_points", "conditioning", "vocabulary_buckets", "velocity_input"});
    auto& w = c.network;
    w.image_px = n.Get("image_px", w.image_px);
    w.patch_px = n.Get("patch_px", w.patch_px);
    w.width = n.Get("width", w.width);
    w.layers = n.Get("layers", w.layers);
    w.heads = n.Get("heads", w.heads);
    w.feedforward = n.Get("feedforward", w.feedforward);
    w.dropout = n.Get("dropout", w.dropout);
    w.horizon = n.Get("horizon", w.horizon);
    w.max_points = n.Get("max_points", w.max_points);
    w.vocabulary_buckets = n.Get("vocabulary_buckets", w.vocabulary_buckets);
    w.velocity_input = n.Get("velocity_input", w.velocity_input);
    const std::string cond = n.Get("conditioning", std::string("triplet"));
    if (cond == "triplet") {
      w.conditioning = Conditioning::kTriplet;
    } else if (cond == "language") {
      w.conditioning = Conditioning::kLanguage;
    } else {
      n["conditioning"].Fail("'triplet' or 'language'");
    }
    if (w.image_px < 32 || w.image_px % 32 != 0) n["image_px"].Fail("a multiple of 32 (the mask encoder's stride)");
    if (w.patch_px < 4 || w.image_px % w.patch_px != 0) n["patch_px"].Fail("a divisor of image_px, >= 4");
    if (w.width < 8) n["width"].Fail("an integer >= 8");
    if (w.layers < 1) n["layers"].Fail("an integer >= 1");
    if (w.heads < 1 || w.width % w.heads != 0) n["heads"].Fail("a divisor of width");
    if (w.feedforward < 1) n["feedforward"].Fail("an integer >= 1");
    if (w.dropout < 0 || w.dropout >= 1) n["dropout"].Fail("a number in [0, 1)");
    if (w.horizon < 1) n["horizon"].Fail("an integer >= 1");
    if (w.max_points < 1) n["max_points"].Fail("an integer >= 1");
    if (w.vocabulary_buckets < 2) n["vocabulary_buckets"].Fail("an integer >= 2");
  }
  if (root.Has("aux")) {
    const auto a = root["aux"];
    a.RequireOnlyKeys({"patch_mask_ratio", "reconstruction_weight", "relation_weight"});
    c.aux.patch_mask_ratio = a.Get("patch_mask_ratio", c.aux.patch_mask_ratio);
    c.aux.reconstruction_weight = a.Get("reconstruction_weight", c.aux.reconstruction_weight);
    c.aux.relation_weight = a.Get("relation_weight", c.aux.relation_weight);
    if (c.aux.patch_mask_ratio < 0 || c.aux.patch_mask_ratio >= 1) a["patch_mask_ratio"].Fail("a number in [0, 1)");
    if (c.aux.reconstruction_weight < 0) a["reconstruction_weight"].Fail("a number >= 0");
    if (c.aux.relation_weight < 0) a["relation_weight"].Fail("a number >= 0");
  }
  if (root.Has("augment")) {
    const auto a = root["augment"];
    a.RequireOnlyKeys({"colour_jitter", "shift_px"});
    c.augment.colour_jitter = a.Get("colour_jitter", c.augment.colour_jitter);
    c.augment.shift_px = a.Get("shift_px", c.augment.shift_px);
    if (c.augment.colour_jitter < 0 || c.augment.colour_jitter >= 1) a["colour_jitter"].Fail("a number in [0, 1)");
    if (c.augment.shift_px < 0 || c.augment.shift_px > 16) a["shift_px"].Fail("an integer in [0, 16]");
  }
  if (root.Has("data")) {
    const auto d = root["data"];
    d.RequireOnlyKeys({"files", "stride", "test_every", "validation_demos", "source"});
    if (d.Has("files")) {
      const auto files = d["files"];
      for (size_t i = 0; i < files.size(); ++i) c.data.files.push_back(files[i].AsString());
    }
    c.data.stride = d.Get("stride", c.data.stride);
    c.data.test_every = d.Get("test_every", c.data.test_every);
    c.data.validation_demos = d.Get("validation_demos", c.data.validation_demos);
    c.data.source = d.Get("source", c.data.source);
    if (c.data.stride < 1) d["stride"].Fail("an integer >= 1");
    if (c.data.test_every < 2) d["test_every"].Fail("an integer >= 2");
    if (c.data.validation_demos < 0) d["validation_demos"].Fail("an integer >= 0");
    if (c.data.source != "gt" && c.data.source != "lk") d["source"].Fail("'gt' or 'lk'");
  }
  if (root.Has("training")) c.training = learning::TrainOptionsFromConfig(root["training"]);
  return c;
}

TrackConfig LoadTrackConfig(const std::string& path) { return TrackConfigFromYaml(config::ReadTextFile(path), path); }

std::string ModelName(const TrackConfig& c) {
  return c.network.conditioning == Conditioning::kTriplet ? "track" : "track_language";
}

std::vector<int64_t> TrackInputShape(const TrackNetworkConfig& n) {
  return {n.image_px, n.patch_px, n.max_points, n.horizon, n.width, n.layers, n.velocity_input ? 1 : 0};
}

}  // namespace tts::track
