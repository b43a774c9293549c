#include "controllers/tts/relation/verifier_config.h"

#include "common/config/text_file.h"

namespace tts::relation {

VerifierConfig VerifierConfigFromYaml(const std::string& text, const std::string& source) {
  const auto root = config::ConfigNode::Parse(text, source);
  root.RequireOnlyKeys({"model", "features", "network", "data", "training", "modelled_call_s"});
  if (!root.Has("model") || root["model"].AsString() != "verifier") {
    if (root.Has("model")) root["model"].Fail("'verifier'");
  }
  VerifierConfig c;
  c.yaml = text;
  if (root.Has("features")) {
    const auto f = root["features"];
    f.RequireOnlyKeys({"crop_px", "margin"});
    c.features.crop_px = f.Get("crop_px", c.features.crop_px);
    c.features.margin = f.Get("margin", c.features.margin);
    if (c.features.crop_px < 16 || c.features.crop_px % 16 != 0) f["crop_px"].Fail("a multiple of 16, >= 16");
    if (c.features.margin < 0) f["margin"].Fail("a number >= 0");
  }
  if (root.Has("network")) {
    const auto n = root["network"];
    n.RequireOnlyKeys({"channels", "hidden", "dropout"});
    c.network.channels = n.Get("channels", c.network.channels);
    c.network.hidden = n.Get("hidden", c.network.hidden);
    c.network.dropout = n.Get("dropout", c.network.dropout);
    if (c.network.channels < 4) n["channels"].Fail("an integer >= 4");
    if (c.network.hidden < 8) n["hidden"].Fail("an integer >= 8");
    if (c.network.dropout < 0 || c.network.dropout >= 1) n["dropout"].Fail("a number in [0, 1)");
  }
  if (root.Has("data")) c.data = LtpDataConfigFromNode(root["data"]);
  if (root.Has("training")) c.training = learning::TrainOptionsFromConfig(root["training"]);
  if (root.Has("modelled_call_s")) {
    c.modelled_call_s = root["modelled_call_s"].AsDouble();
    if (!(c.modelled_call_s >= 0)) root["modelled_call_s"].Fail("a number of seconds >= 0");
  }
  return c;
}

VerifierConfig LoadVerifierConfig(const std::string& path) {
  return VerifierConfigFromYaml(config::ReadTextFile(path), path);
}

}  // namespace tts::relation
