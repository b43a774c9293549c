#include "controllers/tts/relation/verifier_config.h"

#include <fstream>
#include <sstream>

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
  if (root.Has("data")) {
    const auto d = root["data"];
    d.RequireOnlyKeys({"files", "stride", "validation_demos"});
    if (d.Has("files")) {
      const auto files = d["files"];
      for (size_t i = 0; i < files.size(); ++i) c.data.files.push_back(files[i].AsString());
    }
    c.data.stride = d.Get("stride", c.data.stride);
    c.data.validation_demos = d.Get("validation_demos", c.data.validation_demos);
    if (c.data.stride < 1) d["stride"].Fail("an integer >= 1");
    if (c.data.validation_demos < 0) d["validation_demos"].Fail("an integer >= 0");
  }
  if (root.Has("training")) c.training = learning::TrainOptionsFromConfig(root["training"]);
  if (root.Has("modelled_call_s")) {
    c.modelled_call_s = root["modelled_call_s"].AsDouble();
    if (!(c.modelled_call_s >= 0)) root["modelled_call_s"].Fail("a number of seconds >= 0");
  }
  return c;
}

VerifierConfig LoadVerifierConfig(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw config::ConfigError(path + ": cannot read the config file");
  std::stringstream s;
  s << in.rdbuf();
  return VerifierConfigFromYaml(s.str(), path);
}

}  // namespace tts::relation
