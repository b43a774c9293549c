// LibTorch implementation of the learned verifier (relation/verifier_model.h). The only file
// of the verifier that includes torch headers.

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include <torch/torch.h>

#include "common/relations/vocabulary.h"
#include "controllers/tts/learning/train_loop_torch.h"
#include "controllers/tts/relation/change_flag.h"
#include "controllers/tts/relation/ltp_model.h"
#include "controllers/tts/relation/verifier_model.h"

namespace tts::relation {

namespace {

constexpr double kPairGeometryScale = 10.0;
// The depth byte's step in the units the network sees (decimetres).
constexpr double kDepthUnitsPerStep = kVerifierDepthStepM / 0.1;

int NumRelations() { return static_cast<int>(relations::Vocabulary().size()); }

// One view's crop -> features: four stride-2 convolutions (crop/16 per side), then a 2x2 grid.
struct PairCnnImpl : torch::nn::Module {
  explicit PairCnnImpl(int c) {
    int in = kVerifierChannels;
    for (int k = 0; k < 4; ++k) {
      const int out = c << k;
      convs.push_back(register_module("conv" + std::to_string(k + 1),
                                      torch::nn::Conv2d(torch::nn::Conv2dOptions(in, out, 3).stride(2).padding(1))));
      in = out;
    }
    out_features = in * 4;
  }
  torch::Tensor forward(torch::Tensor x) {
    for (auto& conv : convs) x = torch::relu(conv(x));
    return torch::adaptive_avg_pool2d(x, {2, 2}).flatten(1);
  }
  std::vector<torch::nn::Conv2d> convs;
  int out_features = 0;
};
TORCH_MODULE(PairCnn);

struct VerifierNetImpl : torch::nn::Module {
  explicit VerifierNetImpl(const VerifierNetworkConfig& c) : cfg(c) {
    cnn = register_module("cnn", PairCnn(c.channels));
    const int g = kNumViews * kGeometrySize;
    const int in = kNumViews * cnn->out_features + 3 * g + 2 * kNumKinds + kProprioSize;
    fc1 = register_module("fc1", torch::nn::Linear(in, c.hidden));
    fc2 = register_module("fc2", torch::nn::Linear(c.hidden, c.hidden));
    fc3 = register_module("fc3", torch::nn::Linear(c.hidden, NumRelations()));
    drop = register_module("drop", torch::nn::Dropout(c.dropout));
  }
  // crops [B,V,C,P,P] uint8, geometry [B,2,V,G], kinds [B,2] int64, proprio [B,1], feasible [B,R] bool.
  torch::Tensor forward(torch::Tensor crops, torch::Tensor geometry, torch::Tensor kinds, torch::Tensor proprio,
                        torch::Tensor feasible) {
    const int64_t B = crops.size(0), P = crops.size(3);
    auto x = crops.to(torch::kFloat).reshape({B * kNumViews, kVerifierChannels, P, P});
    auto rgbm = x.slice(1, 0, 5) / 255.0;
    auto d = x.slice(1, 5, 6);
    d = torch::where(d > 0, (d - 128.0) * kDepthUnitsPerStep, torch::zeros_like(d));
    auto f = cnn(torch::cat({rgbm, d}, 1)).reshape({B, -1});
    auto g = geometry.reshape({B, 2, kNumViews * kGeometrySize});
    auto gs = g.select(1, 0), go = g.select(1, 1);
    auto k = torch::one_hot(kinds, kNumKinds).to(torch::kFloat).reshape({B, -1});
    auto h = torch::cat({f, gs, go, kPairGeometryScale * (gs - go), k, proprio}, 1);
    h = drop(torch::relu(fc1(h)));
    h = drop(torch::relu(fc2(h)));
    return fc3(h).masked_fill(feasible.logical_not(), kInfeasibleLogit);
  }
  VerifierNetworkConfig cfg;
  PairCnn cnn{nullptr};
  torch::nn::Linear fc1{nullptr}, fc2{nullptr}, fc3{nullptr};
  torch::nn::Dropout drop{nullptr};
};
TORCH_MODULE(VerifierNet);

struct Batch {
  torch::Tensor crops, geometry, kinds, proprio, feasible;
};

Batch MakeBatch(const std::vector<const VerifierInput*>& inputs, int crop_px) {
  const int64_t B = static_cast<int64_t>(inputs.size());
  const int R = NumRelations();
  const int64_t crop_size = int64_t{kNumViews} * kVerifierChannels * crop_px * crop_px;
  const int64_t g = 2 * kNumViews * kGeometrySize;
  Batch b;
  b.crops = torch::empty({B, kNumViews, kVerifierChannels, crop_px, crop_px}, torch::kUInt8);
  b.geometry = torch::empty({B, 2, kNumViews, kGeometrySize});
  b.kinds = torch::empty({B, 2}, torch::kInt64);
  b.proprio = torch::zeros({B, kProprioSize});
  b.feasible = torch::empty({B, R}, torch::kBool);
  uint8_t* cp = b.crops.data_ptr<uint8_t>();
  float* gp = b.geometry.data_ptr<float>();
  int64_t* kp = b.kinds.data_ptr<int64_t>();
  float* wp = b.proprio.data_ptr<float>();
  bool* fp = b.feasible.data_ptr<bool>();
  for (int64_t e = 0; e < B; ++e) {
    const VerifierInput& in = *inputs[e];
    if (in.crop_px != crop_px || static_cast<int64_t>(in.crops.size()) != crop_size ||
        static_cast<int64_t>(in.geometry.size()) != g || static_cast<int>(in.feasible.size()) != R) {
      throw std::invalid_argument("verifier: input of pair (" + in.subject + ", " + in.object + ") has " +
                                  std::to_string(in.crop_px) + " px crops, the model takes " + std::to_string(crop_px) +
                                  " (or its crops/geometry/feasible sizes are wrong)");
    }
    std::copy(in.crops.begin(), in.crops.end(), cp + e * crop_size);
    std::copy(in.geometry.begin(), in.geometry.end(), gp + e * g);
    kp[2 * e] = in.subject_kind;
    kp[2 * e + 1] = in.object_kind;
    // Decimetres, as the LTP's gripper token; only a gripper pair carries it.
    if (in.subject_kind == static_cast<int>(InstanceKind::kGripper)) wp[e] = 10.0f * in.gripper_width_m;
    for (int r = 0; r < R; ++r) fp[e * R + r] = in.feasible[r] != 0;
  }
  return b;
}

class VerifierTask final : public learning::TrainTask {
 public:
  VerifierTask(VerifierNet net, int crop_px, const std::vector<VerifierExample>& train,
               const std::vector<VerifierExample>& val, int batch_size)
      : net_(net), crop_px_(crop_px), train_(train), val_(val), batch_size_(batch_size) {}
  torch::nn::Module& module() override { return *net_; }
  int64_t num_train() const override { return static_cast<int64_t>(train_.size()); }

  std::tuple<torch::Tensor, int64_t> Evaluate(const std::vector<const VerifierExample*>& ex) {
    std::vector<const VerifierInput*> inputs;
    std::vector<int64_t> targets;
    for (const auto* e : ex) {
      inputs.push_back(&e->input);
      targets.push_back(e->code);
    }
    Batch b = MakeBatch(inputs, crop_px_);
    auto logits = net_->forward(b.crops, b.geometry, b.kinds, b.proprio, b.feasible);
    auto t = torch::tensor(targets);
    auto loss = torch::nn::functional::cross_entropy(logits, t);
    return {loss, logits.argmax(1).eq(t).sum().item<int64_t>()};
  }
  torch::Tensor Loss(const std::vector<int64_t>& batch) override {
    std::vector<const VerifierExample*> ex;
    for (int64_t i : batch) ex.push_back(&train_[i]);
    return std::get<0>(Evaluate(ex));
  }
  std::map<std::string, double> Validate() override {
    if (val_.empty()) return {};
    double loss_sum = 0;
    int64_t correct = 0;
    for (size_t b0 = 0; b0 < val_.size(); b0 += batch_size_) {
      std::vector<const VerifierExample*> ex;
      for (size_t i = b0; i < std::min(val_.size(), b0 + batch_size_); ++i) ex.push_back(&val_[i]);
      auto [loss, c] = Evaluate(ex);
      loss_sum += loss.item<double>() * ex.size();
      correct += c;
    }
    const double n = static_cast<double>(val_.size());
    return {{"val_loss", loss_sum / n}, {"val_accuracy", correct / n}};
  }

 private:
  VerifierNet net_;
  int crop_px_;
  const std::vector<VerifierExample>& train_;
  const std::vector<VerifierExample>& val_;
  size_t batch_size_;
};

class TorchVerifier final : public LearnedVerifier {
 public:
  TorchVerifier(VerifierConfig config, learning::CheckpointMeta meta)
      : config_(std::move(config)), meta_(std::move(meta)), net_(config_.network) {
    net_->eval();
  }
  std::string name() const override { return "learned"; }
  const VerifierFeatureConfig& features() const override { return config_.features; }
  double modelled_call_s() const override { return config_.modelled_call_s; }
  void set_modelled_call_s(double s) override { config_.modelled_call_s = s; }

  std::vector<std::vector<float>> Logits(const std::vector<VerifierInput>& pairs) override {
    if (pairs.empty()) return {};
    c10::InferenceMode inference;
    std::vector<const VerifierInput*> inputs;
    for (const auto& p : pairs) inputs.push_back(&p);
    Batch b = MakeBatch(inputs, config_.features.crop_px);
    auto logits = net_->forward(b.crops, b.geometry, b.kinds, b.proprio, b.feasible).contiguous();
    const float* p = logits.data_ptr<float>();
    const int R = NumRelations();
    std::vector<std::vector<float>> out;
    for (size_t e = 0; e < pairs.size(); ++e) out.emplace_back(p + e * R, p + (e + 1) * R);
    return out;
  }
  std::vector<VerifierAnswer> Verify(const std::vector<VerifierInput>& pairs) override {
    const auto logits = Logits(pairs);
    std::vector<VerifierAnswer> out(pairs.size());
    for (size_t e = 0; e < pairs.size(); ++e) {
      out[e].code = FeasibleArgmax(logits[e].data(), pairs[e].feasible.data(), NumRelations());
      if (out[e].code < 0) out[e].note = "no relation is feasible for the pair";
    }
    return out;
  }
  const VerifierConfig& config() const override { return config_; }
  const learning::CheckpointMeta& meta() const override { return meta_; }
  int64_t num_parameters() const override { return learning::CountParameters(*net_); }
  VerifierNet& net() { return net_; }

 private:
  VerifierConfig config_;
  learning::CheckpointMeta meta_;
  VerifierNet net_;
};

}  // namespace

std::unique_ptr<LearnedVerifier> LearnedVerifier::Create(const VerifierConfig& config, uint64_t seed) {
  torch::manual_seed(seed);
  learning::CheckpointMeta meta;
  meta.model = "verifier";
  meta.config_yaml = config.yaml;
  meta.input_shape = VerifierInputShape(config.features);
  return std::make_unique<TorchVerifier>(config, meta);
}

std::unique_ptr<LearnedVerifier> LearnedVerifier::Load(const std::string& path, const VerifierFeatureConfig* expected) {
  const learning::CheckpointMeta meta = learning::ReadCheckpointMeta(path);
  if (meta.model != "verifier") {
    learning::RequireCompatible(meta, "verifier", meta.input_shape, "", path);  // throws naming the model
  }
  const VerifierConfig config = VerifierConfigFromYaml(meta.config_yaml, path + " (stored config)");
  learning::RequireCompatible(meta, "verifier", VerifierInputShape(config.features), "", path);
  if (expected != nullptr) learning::RequireCompatible(meta, "verifier", VerifierInputShape(*expected), "", path);
  auto v = std::make_unique<TorchVerifier>(config, meta);
  learning::LoadCheckpoint(path, *v->net(), nullptr);
  v->net()->eval();
  return v;
}

std::string HashVerifierExamples(const std::vector<VerifierExample>& train, const std::vector<VerifierExample>& val) {
  learning::Fnv1a h;
  for (const auto* set : {&train, &val}) {
    const int64_t count = static_cast<int64_t>(set->size());
    h.Update(&count, sizeof count);
    for (const auto& e : *set) {
      const int v[4] = {e.demo, e.code, e.input.subject_kind, e.input.object_kind};
      h.Update(v, sizeof v);
      h.Update(e.input.subject.data(), e.input.subject.size() + 1);
      h.Update(e.input.object.data(), e.input.object.size() + 1);
      h.UpdateVector(e.input.crops);
      h.UpdateVector(e.input.geometry);
      h.Update(&e.input.gripper_width_m, sizeof e.input.gripper_width_m);
    }
  }
  return h.Hex();
}

VerifierTrainResult TrainVerifier(const VerifierConfig& config, const std::vector<VerifierExample>& train,
                                  const std::vector<VerifierExample>& val, const std::string& commit,
                                  const std::string& out_dir, int64_t stop_after_steps) {
  torch::set_num_threads(config.training.threads);
  torch::manual_seed(config.training.seed);
  VerifierNet net(config.network);
  learning::CheckpointMeta meta;
  meta.model = "verifier";
  meta.config_yaml = config.yaml;
  meta.data_hash = HashVerifierExamples(train, val);
  meta.commit = commit;
  meta.input_shape = VerifierInputShape(config.features);
  VerifierTask task(net, config.features.crop_px, train, val, config.training.batch_size);
  const auto s = learning::RunTraining(task, config.training, meta, out_dir, stop_after_steps);
  learning::WriteTrainedModel(out_dir, meta.model, *net);
  VerifierTrainResult r;
  r.steps = s.steps;
  r.samples_per_s = s.samples_per_s;
  r.resumed = s.resumed;
  r.val_accuracy = learning::FinalValidation(s, "val_accuracy");
  return r;
}

}  // namespace tts::relation
