#include "controllers/tts/relation/endpoint_verifier.h"

#include <iostream>

#include <opencv2/imgcodecs.hpp>

#include "common/config/text_file.h"
#include "common/config/yaml_config.h"
#include "common/relations/vocabulary.h"

namespace tts::relation {

EndpointVerifierConfig EndpointVerifierConfigFromYaml(const std::string& text, const std::string& source) {
  const auto root = config::ConfigNode::Parse(text, source);
  root.RequireOnlyKeys({"model", "endpoint", "features", "modelled_call_s"});
  if (root.Has("model") && root["model"].AsString() != "endpoint_verifier") root["model"].Fail("'endpoint_verifier'");
  EndpointVerifierConfig c;
  c.yaml = text;
  if (!root.Has("endpoint")) root.Fail("an 'endpoint' map (base_url, model, ...)");
  const auto e = root["endpoint"];
  e.RequireOnlyKeys({"base_url", "model", "api_key_env", "timeout_s", "retries", "max_tokens", "guided_choice"});
  if (!e.Has("base_url")) e.Fail("a 'base_url' key, e.g. http://127.0.0.1:8000");
  if (!e.Has("model")) e.Fail("a 'model' key (the served model's name)");
  c.endpoint.base_url = e["base_url"].AsString();
  c.endpoint.model = e["model"].AsString();
  c.endpoint.api_key_env = e.Get("api_key_env", std::string());
  c.endpoint.timeout_s = e.Get("timeout_s", c.endpoint.timeout_s);
  c.endpoint.retries = e.Get("retries", c.endpoint.retries);
  c.endpoint.max_tokens = e.Get("max_tokens", c.endpoint.max_tokens);
  c.guided_choice = e.Get("guided_choice", c.guided_choice);
  if (c.endpoint.base_url.rfind("http://", 0) != 0 && c.endpoint.base_url.rfind("https://", 0) != 0) {
    e["base_url"].Fail("an http:// or https:// URL");
  }
  if (c.endpoint.model.empty()) e["model"].Fail("a non-empty model name");
  if (!(c.endpoint.timeout_s > 0)) e["timeout_s"].Fail("a number of seconds > 0");
  if (c.endpoint.retries < 0) e["retries"].Fail("an integer >= 0");
  if (c.endpoint.max_tokens < 1) e["max_tokens"].Fail("an integer >= 1");
  if (root.Has("features")) {
    const auto f = root["features"];
    f.RequireOnlyKeys({"crop_px", "margin"});
    c.features.crop_px = f.Get("crop_px", c.features.crop_px);
    c.features.margin = f.Get("margin", c.features.margin);
    if (c.features.crop_px < 16) f["crop_px"].Fail("an integer >= 16");
    if (c.features.margin < 0) f["margin"].Fail("a number >= 0");
  }
  if (root.Has("modelled_call_s")) {
    c.modelled_call_s = root["modelled_call_s"].AsDouble();
    if (!(c.modelled_call_s >= 0)) root["modelled_call_s"].Fail("a number of seconds >= 0");
  }
  return c;
}

namespace {

std::string Trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t\r\n");
  if (a == std::string::npos) return "";
  const size_t b = s.find_last_not_of(" \t\r\n");
  return s.substr(a, b - a + 1);
}

std::vector<uint8_t> Png(const std::vector<uint8_t>& rgb, int side) {
  cv::Mat img(side, side, CV_8UC3);
  for (int k = 0; k < side * side; ++k) {
    // OpenCV stores BGR.
    img.data[3 * k + 0] = rgb[3 * k + 2];
    img.data[3 * k + 1] = rgb[3 * k + 1];
    img.data[3 * k + 2] = rgb[3 * k + 0];
  }
  std::vector<uint8_t> png;
  cv::imencode(".png", img, png);
  return png;
}

class EndpointVerifier final : public RelationVerifier {
 public:
  explicit EndpointVerifier(const EndpointVerifierConfig& c) : config_(c), client_(c.endpoint) {}
  std::string name() const override { return "endpoint"; }
  const VerifierFeatureConfig& features() const override { return config_.features; }
  double modelled_call_s() const override { return config_.modelled_call_s; }

  std::vector<VerifierAnswer> Verify(const std::vector<VerifierInput>& pairs) override {
    std::vector<VerifierAnswer> out;
    for (const auto& p : pairs) out.push_back(VerifyOne(p));
    return out;
  }

 private:
  VerifierAnswer VerifyOne(const VerifierInput& p) const {
    std::vector<std::string> allowed;
    for (size_t r = 0; r < p.feasible.size(); ++r) {
      if (p.feasible[r]) allowed.push_back(relations::Name(static_cast<int>(r)));
    }
    VerifierAnswer a;
    if (allowed.empty()) {
      a.note = "no relation is feasible for the pair";
      return a;
    }
    std::string list;
    for (const auto& n : allowed) list += (list.empty() ? "" : ", ") + n;
    const std::string text =
        "Two instances are marked: x = " + p.subject + " and y = " + p.object +
        ". For each of the two camera views (third-person, then eye-in-hand) you get the crop around both "
        "(everything else blacked out) and a mask image with x in red and y in blue. Which relation r makes "
        "(x, r, y) true now? Answer with exactly one of: " +
        list + ". Reply with the relation name only.";
    std::vector<std::vector<uint8_t>> pngs;
    for (int v = 0; v < kNumViews; ++v) {
      pngs.push_back(Png(VerifierRgb(p, v), p.crop_px));
      pngs.push_back(Png(VerifierMaskOverlay(p, v), p.crop_px));
    }
    nlohmann::json body;
    body["messages"] = nlohmann::json::array({endpoint::UserMessageWithImages(text, pngs)});
    body["temperature"] = 0;
    body["response_format"] = {{"type", "json_schema"},
                               {"json_schema",
                                {{"name", "relation"},
                                 {"strict", true},
                                 {"schema",
                                  {{"type", "object"},
                                   {"properties", {{"relation", {{"type", "string"}, {"enum", allowed}}}}},
                                   {"required", {"relation"}},
                                   {"additionalProperties", false}}}}}};
    if (config_.guided_choice) body["guided_choice"] = allowed;
    const endpoint::ChatResult r = client_.Complete(body);
    const std::string pair = "(" + p.subject + ", " + p.object + ")";
    if (!r.ok) {
      a.note = r.error;
      std::cerr << "endpoint verifier: " << pair << ": no answer after " << r.attempts << " attempt(s): " << r.error
                << "\n";
      return a;
    }
    const std::string name = ParseRelationReply(r.content, allowed);
    if (name.empty()) {
      a.note = "reply not one of {" + list + "}: '" + config::OneLineExcerpt(client_.Mask(r.content), 80) + "'";
      std::cerr << "endpoint verifier: " << pair << ": " << a.note << "; not confirmed\n";
      return a;
    }
    a.code = relations::Code(name);
    return a;
  }

  EndpointVerifierConfig config_;
  endpoint::ChatClient client_;
};

}  // namespace

std::string ParseRelationReply(const std::string& reply, const std::vector<std::string>& allowed) {
  std::string s = Trim(reply);
  if (!s.empty() && s.front() == '{') {
    try {
      const auto j = nlohmann::json::parse(s);
      if (!j.is_object() || j.size() != 1 || !j.contains("relation") || !j["relation"].is_string()) return "";
      s = j["relation"].get<std::string>();
    } catch (const nlohmann::json::exception&) {
      return "";
    }
  }
  for (const auto& a : allowed) {
    if (s == a) return a;
  }
  return "";
}

std::unique_ptr<RelationVerifier> MakeEndpointVerifier(const EndpointVerifierConfig& config) {
  return std::make_unique<EndpointVerifier>(config);
}

}  // namespace tts::relation
