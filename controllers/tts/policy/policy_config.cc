#include "controllers/tts/policy/policy_config.h"

#include "common/config/text_file.h"
#include "controllers/tts/policy/policy_input.h"

namespace tts::policy {

PolicyConfig PolicyConfigFromYaml(const std::string& text, const std::string& source) {
  const auto root = config::ConfigNode::Parse(text, source);
  root.RequireOnlyKeys({"model", "network", "augment", "data", "training"});
  if (root.Has("model") && root["model"].AsString() != "policy") root["model"].Fail("'policy'");
  PolicyConfig c;
  c.yaml = text;
  if (root.Has("network")) {
    const auto n = root["network"];
    n.RequireOnlyKeys({"image_px", "width", "layers", "heads", "feedforward", "dropout", "chunk", "track_prior",
                       "track_points", "track_horizon", "reference_frames", "image_pool", "output", "object_estimates", "grip_classes",
                       "y_estimate"});
    auto& w = c.network;
    w.image_px = n.Get("image_px", w.image_px);
    w.width = n.Get("width", w.width);
    w.layers = n.Get("layers", w.layers);
    w.heads = n.Get("heads", w.heads);
    w.feedforward = n.Get("feedforward", w.feedforward);
    w.dropout = n.Get("dropout", w.dropout);
    w.chunk = n.Get("chunk", w.chunk);
    w.track_prior = n.Get("track_prior", w.track_prior);
    w.track_points = n.Get("track_points", w.track_points);
    w.track_horizon = n.Get("track_horizon", w.track_horizon);
    w.reference_frames = n.Get("reference_frames", w.reference_frames);
    w.image_pool = n.Get("image_pool", w.image_pool);
    w.output = n.Get("output", w.output);
    w.object_estimates = n.Get("object_estimates", w.object_estimates);
    w.grip_classes = n.Get("grip_classes", w.grip_classes);
    w.y_estimate = n.Get("y_estimate", w.y_estimate);
    if (w.image_pool != "flatten" && w.image_pool != "mean") n["image_pool"].Fail("'flatten' or 'mean'");
    if (w.output != "chunk" && w.output != "waypoint" && w.output != "anchored")
      n["output"].Fail("'chunk', 'waypoint' or 'anchored'");
    if (w.output != "chunk") {
      if (n.Has("chunk") && w.chunk != 1) n["chunk"].Fail("1 or left out (output: " + w.output + " predicts one pose)");
      w.chunk = 1;
    }
    if (w.output == "anchored" && !w.object_estimates)
      n["output"].Fail("'chunk' or 'waypoint' without object_estimates (output: anchored is relative to their tops)");
    if (w.output == "anchored" && w.reference_frames)
      n["reference_frames"].Fail("false or left out with output: anchored (its anchors are the reference frames)");
    if (w.y_estimate != "all_views" && w.y_estimate != "third_person")
      n["y_estimate"].Fail("'all_views' or 'third_person'");
    if (w.y_estimate != "all_views" && !w.object_estimates)
      n["y_estimate"].Fail("'all_views' or left out without object_estimates (it says where that token's y comes from)");
    if (w.grip_classes && w.output != "anchored") n["grip_classes"].Fail("false or left out (only output: anchored has classes)");
    if (w.image_px < 32 || w.image_px % 16 != 0) n["image_px"].Fail("a multiple of 16, >= 32 (the encoder's stride)");
    if (w.width < 8) n["width"].Fail("an integer >= 8");
    if (w.layers < 1) n["layers"].Fail("an integer >= 1");
    if (w.heads < 1 || w.width % w.heads != 0) n["heads"].Fail("a divisor of width");
    if (w.feedforward < 1) n["feedforward"].Fail("an integer >= 1");
    if (w.dropout < 0 || w.dropout >= 1) n["dropout"].Fail("a number in [0, 1)");
    if (w.chunk < 1 || w.chunk > 64) n["chunk"].Fail("an integer in [1, 64]");
    if (w.track_points < 2 || w.track_points % 2 != 0) n["track_points"].Fail("an even integer >= 2");
    if (w.track_horizon < 1) n["track_horizon"].Fail("an integer >= 1");
  }
  if (root.Has("augment")) {
    const auto a = root["augment"];
    a.RequireOnlyKeys({"shift_px", "proprio_noise"});
    c.augment.shift_px = a.Get("shift_px", c.augment.shift_px);
    c.augment.proprio_noise = a.Get("proprio_noise", c.augment.proprio_noise);
    if (c.augment.shift_px < 0 || c.augment.shift_px > 16) a["shift_px"].Fail("an integer in [0, 16]");
    if (c.augment.proprio_noise < 0 || c.augment.proprio_noise > 1) a["proprio_noise"].Fail("a number in [0, 1]");
  }
  if (root.Has("data")) {
    const auto d = root["data"];
    d.RequireOnlyKeys({"files", "stride", "validation_demos", "labels", "ltp_checkpoint", "track_checkpoint",
                       "anchor_radius_m"});
    if (d.Has("files")) {
      const auto files = d["files"];
      for (size_t i = 0; i < files.size(); ++i) c.data.files.push_back(files[i].AsString());
    }
    c.data.stride = d.Get("stride", c.data.stride);
    c.data.validation_demos = d.Get("validation_demos", c.data.validation_demos);
    c.data.labels = d.Get("labels", c.data.labels);
    c.data.ltp_checkpoint = d.Get("ltp_checkpoint", c.data.ltp_checkpoint);
    c.data.track_checkpoint = d.Get("track_checkpoint", c.data.track_checkpoint);
    c.data.anchor_radius_m = d.Get("anchor_radius_m", c.data.anchor_radius_m);
    if (c.data.anchor_radius_m <= 0 || c.data.anchor_radius_m > 0.5) d["anchor_radius_m"].Fail("a number in (0, 0.5] (m)");
    if (c.data.stride < 1) d["stride"].Fail("an integer >= 1");
    if (c.data.validation_demos < 0) d["validation_demos"].Fail("an integer >= 0");
    if (c.data.labels != "ltp" && c.data.labels != "annotated_only") d["labels"].Fail("'ltp' or 'annotated_only'");
  }
  if (root.Has("training")) c.training = learning::TrainOptionsFromConfig(root["training"]);
  return c;
}

PolicyConfig LoadPolicyConfig(const std::string& path) { return PolicyConfigFromYaml(config::ReadTextFile(path), path); }

std::vector<int64_t> PolicyInputShape(const PolicyNetworkConfig& n) {
  std::vector<int64_t> shape = {n.image_px, kImageChannels, kProprioSize, SubgoalSize(), n.track_prior ? n.track_points : 0,
                                n.track_horizon, n.chunk, n.width, n.layers};
  if (n.reference_frames) shape.push_back(1);  // a head of another size
  if (n.image_pool == "mean") shape.push_back(2);  // an image layer of another size
  if (n.output == "waypoint") shape.push_back(3);  // the same weights, another meaning
  if (n.object_estimates) shape.push_back(4);  // one more token
  if (n.output == "anchored") shape.push_back(5);  // a head of another size
  if (n.grip_classes) shape.push_back(6);  // and another
  if (n.y_estimate == "third_person") shape.push_back(7);  // the same weights, another meaning
  return shape;
}

}  // namespace tts::policy
