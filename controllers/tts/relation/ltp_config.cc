#include "controllers/tts/relation/ltp_config.h"

#include "common/config/text_file.h"

namespace tts::relation {

LtpDataConfig LtpDataConfigFromNode(const config::ConfigNode& d) {
  LtpDataConfig data;
  d.RequireOnlyKeys({"files", "stride", "validation_demos", "mirror_pans"});
  if (d.Has("files")) {
    const auto files = d["files"];
    for (size_t i = 0; i < files.size(); ++i) data.files.push_back(files[i].AsString());
  }
  data.stride = d.Get("stride", data.stride);
  data.validation_demos = d.Get("validation_demos", data.validation_demos);
  data.mirror_pans = d.Get("mirror_pans", data.mirror_pans);
  if (data.stride < 1) d["stride"].Fail("an integer >= 1");
  if (data.validation_demos < 0) d["validation_demos"].Fail("an integer >= 0");
  return data;
}

LtpConfig LtpConfigFromYaml(const std::string& text, const std::string& source) {
  const auto root = config::ConfigNode::Parse(text, source);
  root.RequireOnlyKeys({"model", "features", "network", "data", "training"});
  if (root.Has("model") && root["model"].AsString() != "ltp") root["model"].Fail("'ltp'");
  LtpConfig c;
  c.yaml = text;
  if (root.Has("features")) {
    const auto f = root["features"];
    f.RequireOnlyKeys({"crop_px", "margin"});
    c.features.crop_px = f.Get("crop_px", c.features.crop_px);
    c.features.margin = f.Get("margin", c.features.margin);
    if (c.features.crop_px < 8 || c.features.crop_px % 8 != 0) f["crop_px"].Fail("a multiple of 8, >= 8");
    if (c.features.margin < 0) f["margin"].Fail("a number >= 0");
  }
  if (root.Has("network")) {
    const auto n = root["network"];
    n.RequireOnlyKeys({"width", "layers", "heads", "feedforward", "dropout", "cnn_channels"});
    c.network.width = n.Get("width", c.network.width);
    c.network.layers = n.Get("layers", c.network.layers);
    c.network.heads = n.Get("heads", c.network.heads);
    c.network.feedforward = n.Get("feedforward", c.network.feedforward);
    c.network.dropout = n.Get("dropout", c.network.dropout);
    c.network.cnn_channels = n.Get("cnn_channels", c.network.cnn_channels);
    if (c.network.width < 8) n["width"].Fail("an integer >= 8");
    if (c.network.layers < 1) n["layers"].Fail("an integer >= 1");
    if (c.network.heads < 1 || c.network.width % c.network.heads != 0) n["heads"].Fail("a divisor of width");
    if (c.network.feedforward < 1) n["feedforward"].Fail("an integer >= 1");
    if (c.network.dropout < 0 || c.network.dropout >= 1) n["dropout"].Fail("a number in [0, 1)");
    if (c.network.cnn_channels < 4) n["cnn_channels"].Fail("an integer >= 4");
  }
  if (root.Has("data")) c.data = LtpDataConfigFromNode(root["data"]);
  if (root.Has("training")) c.training = learning::TrainOptionsFromConfig(root["training"]);
  return c;
}

LtpConfig LoadLtpConfig(const std::string& path) { return LtpConfigFromYaml(config::ReadTextFile(path), path); }

}  // namespace tts::relation
