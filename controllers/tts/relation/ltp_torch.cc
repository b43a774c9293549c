// LibTorch implementation of the LTP (relation/ltp_model.h). The only file of the relation
// predictor that includes torch headers.

#include <algorithm>
#include <stdexcept>

#include <torch/torch.h>

#include "common/relations/vocabulary.h"
#include "controllers/tts/learning/train_loop_torch.h"
#include "controllers/tts/relation/ltp_model.h"

namespace tts::relation {

namespace {

constexpr double kPairGeometryScale = 10.0;

int NumRelations() { return static_cast<int>(relations::Vocabulary().size()); }

// Crops -> per-view feature vector: three stride-2 convolutions and a global average.
struct CropCnnImpl : torch::nn::Module {
  explicit CropCnnImpl(int out_channels) {
    const int c1 = std::max(4, out_channels / 4), c2 = std::max(4, out_channels / 2);
    conv1 = register_module("conv1",
                            torch::nn::Conv2d(torch::nn::Conv2dOptions(kCropChannels, c1, 3).stride(2).padding(1)));
    conv2 = register_module("conv2", torch::nn::Conv2d(torch::nn::Conv2dOptions(c1, c2, 3).stride(2).padding(1)));
    conv3 =
        register_module("conv3", torch::nn::Conv2d(torch::nn::Conv2dOptions(c2, out_channels, 3).stride(2).padding(1)));
  }
  torch::Tensor forward(torch::Tensor x) {
    x = torch::relu(conv1(x));
    x = torch::relu(conv2(x));
    x = torch::relu(conv3(x));
    return x.mean({2, 3});
  }
  torch::nn::Conv2d conv1{nullptr}, conv2{nullptr}, conv3{nullptr};
};
TORCH_MODULE(CropCnn);

struct LtpNetImpl : torch::nn::Module {
  explicit LtpNetImpl(const LtpNetworkConfig& c) : cfg(c) {
    cnn = register_module("cnn", CropCnn(c.cnn_channels));
    const int token_in = kNumViews * (c.cnn_channels + kGeometrySize) + kNumKinds + kProprioSize;
    embed = register_module("embed", torch::nn::Linear(token_in, c.width));
    auto layer =
        torch::nn::TransformerEncoderLayerOptions(c.width, c.heads).dim_feedforward(c.feedforward).dropout(c.dropout);
    encoder = register_module("encoder",
                              torch::nn::TransformerEncoder(torch::nn::TransformerEncoderOptions(layer, c.layers)));
    // The pair head also sees the difference of the two tokens' raw geometry (world centroids,
    // heights, boxes), scaled up: a scale's state or "on" hinge on centimetres.
    pair1 = register_module("pair1", torch::nn::Linear(2 * c.width + kNumViews * kGeometrySize, c.width));
    pair2 = register_module("pair2", torch::nn::Linear(c.width, NumRelations()));
  }
  // crops [B,N,V,C,P,P], geometry [B,N,V,G], kinds [B,N] int64, pad [B,N] bool (true = padding),
  // feasible [B,N,N,R] bool -> logits [B,N,N,R].
  torch::Tensor forward(torch::Tensor crops, torch::Tensor geometry, torch::Tensor kinds, torch::Tensor proprio,
                        torch::Tensor pad, torch::Tensor feasible) {
    const int64_t B = crops.size(0), N = crops.size(1), P = crops.size(4);
    auto f = cnn(crops.reshape({B * N * kNumViews, kCropChannels, P, P})).reshape({B, N, -1});
    auto k = torch::one_hot(kinds, kNumKinds).to(torch::kFloat);
    auto tokens = embed(torch::cat({f, geometry.reshape({B, N, -1}), k, proprio}, 2));  // [B,N,d]
    auto h = encoder->forward(tokens.transpose(0, 1), /*src_mask=*/torch::Tensor(), /*src_key_padding_mask=*/pad)
                 .transpose(0, 1);
    const int64_t d = cfg.width;
    auto hi = h.unsqueeze(2).expand({B, N, N, d});
    auto hj = h.unsqueeze(1).expand({B, N, N, d});
    auto g = geometry.reshape({B, N, kNumViews * kGeometrySize});
    auto dg = kPairGeometryScale * (g.unsqueeze(2) - g.unsqueeze(1));  // [B,N,N,V*G]: g_i - g_j
    auto logits = pair2(torch::relu(pair1(torch::cat({hi, hj, dg}, 3))));
    return logits.masked_fill(feasible.logical_not(), kInfeasibleLogit);
  }
  LtpNetworkConfig cfg;
  CropCnn cnn{nullptr};
  torch::nn::Linear embed{nullptr}, pair1{nullptr}, pair2{nullptr};
  torch::nn::TransformerEncoder encoder{nullptr};
};
TORCH_MODULE(LtpNet);

struct Batch {
  torch::Tensor crops, geometry, kinds, proprio, pad, feasible;
};

Batch MakeBatch(const std::vector<const LtpInput*>& inputs, int crop_px) {
  const int64_t B = static_cast<int64_t>(inputs.size());
  int64_t N = 1;
  for (const auto* in : inputs) N = std::max<int64_t>(N, in->size());
  const int R = NumRelations();
  const int64_t crop_size = int64_t{kCropChannels} * crop_px * crop_px;
  Batch b;
  b.crops = torch::zeros({B, N, kNumViews, kCropChannels, crop_px, crop_px});
  b.geometry = torch::zeros({B, N, kNumViews, kGeometrySize});
  b.kinds = torch::full({B, N}, static_cast<int64_t>(InstanceKind::kObject), torch::kInt64);
  b.proprio = torch::zeros({B, N, kProprioSize});
  b.pad = torch::ones({B, N}, torch::kBool);
  b.feasible = torch::zeros({B, N, N, R}, torch::kBool);
  float* cp = b.crops.data_ptr<float>();
  float* gp = b.geometry.data_ptr<float>();
  int64_t* kp = b.kinds.data_ptr<int64_t>();
  float* wp = b.proprio.data_ptr<float>();
  bool* pp = b.pad.data_ptr<bool>();
  bool* fp = b.feasible.data_ptr<bool>();
  for (int64_t e = 0; e < B; ++e) {
    const LtpInput& in = *inputs[e];
    if (in.crop_px != crop_px) {
      throw std::invalid_argument("LTP: input crops are " + std::to_string(in.crop_px) + " px, the model takes " +
                                  std::to_string(crop_px));
    }
    const int64_t n = in.size();
    std::copy(in.crops.begin(), in.crops.end(), cp + e * N * kNumViews * crop_size);
    std::copy(in.geometry.begin(), in.geometry.end(), gp + e * N * kNumViews * kGeometrySize);
    for (int64_t i = 0; i < n; ++i) {
      kp[e * N + i] = in.kinds[i];
      // Decimetres, so the opening (0-0.08 m) spans a useful range.
      if (in.kinds[i] == static_cast<int>(InstanceKind::kGripper)) wp[e * N + i] = 10.0f * in.gripper_width_m;
      pp[e * N + i] = false;
      for (int64_t j = 0; j < n; ++j) {
        for (int r = 0; r < R; ++r) fp[((e * N + i) * N + j) * R + r] = in.feasible[(i * n + j) * R + r] != 0;
      }
    }
  }
  // Rows of padding tokens: let them attend to something so no softmax row is all -inf.
  return b;
}

class LtpTask final : public learning::TrainTask {
 public:
  LtpTask(LtpNet net, int crop_px, const std::vector<LtpExample>& train, const std::vector<LtpExample>& val,
          int batch_size)
      : net_(net), crop_px_(crop_px), train_(train), val_(val), batch_size_(batch_size) {}
  torch::nn::Module& module() override { return *net_; }
  int64_t num_train() const override { return static_cast<int64_t>(train_.size()); }

  // Loss and counts of a batch of examples.
  std::tuple<torch::Tensor, int64_t, int64_t> Evaluate(const std::vector<const LtpExample*>& ex) {
    std::vector<const LtpInput*> inputs;
    for (const auto* e : ex) inputs.push_back(&e->input);
    Batch b = MakeBatch(inputs, crop_px_);
    auto logits = net_->forward(b.crops, b.geometry, b.kinds, b.proprio, b.pad, b.feasible);
    const int64_t N = logits.size(1);
    std::vector<int64_t> rows, targets;
    for (size_t e = 0; e < ex.size(); ++e) {
      for (const auto& l : ex[e]->labels) {
        rows.push_back((static_cast<int64_t>(e) * N + l.subject) * N + l.object);
        targets.push_back(l.code);
      }
    }
    if (rows.empty()) return {torch::zeros({}, torch::requires_grad()), 0, 0};
    auto flat = logits.reshape({-1, NumRelations()}).index_select(0, torch::tensor(rows));
    auto t = torch::tensor(targets);
    auto loss = torch::nn::functional::cross_entropy(flat, t);
    const int64_t correct = flat.argmax(1).eq(t).sum().item<int64_t>();
    return {loss, correct, static_cast<int64_t>(rows.size())};
  }

  torch::Tensor Loss(const std::vector<int64_t>& batch) override {
    std::vector<const LtpExample*> ex;
    for (int64_t i : batch) ex.push_back(&train_[i]);
    return std::get<0>(Evaluate(ex));
  }

  std::map<std::string, double> Validate() override {
    if (val_.empty()) return {};
    double loss_sum = 0;
    int64_t correct = 0, total = 0;
    for (size_t b0 = 0; b0 < val_.size(); b0 += batch_size_) {
      std::vector<const LtpExample*> ex;
      for (size_t i = b0; i < std::min(val_.size(), b0 + batch_size_); ++i) ex.push_back(&val_[i]);
      auto [loss, c, n] = Evaluate(ex);
      loss_sum += loss.item<double>() * n;
      correct += c;
      total += n;
    }
    return {{"val_loss", loss_sum / std::max<int64_t>(total, 1)},
            {"val_accuracy", static_cast<double>(correct) / std::max<int64_t>(total, 1)}};
  }

 private:
  LtpNet net_;
  int crop_px_;
  const std::vector<LtpExample>& train_;
  const std::vector<LtpExample>& val_;
  size_t batch_size_;
};

class TorchLtpPredictor final : public LtpPredictor {
 public:
  TorchLtpPredictor(LtpConfig config, learning::CheckpointMeta meta)
      : config_(std::move(config)), meta_(std::move(meta)), net_(config_.network) {
    net_->eval();
  }
  std::vector<float> Logits(const LtpInput& input) override {
    c10::InferenceMode inference;  // no autograd bookkeeping at all (cheaper than NoGradGuard)
    const int64_t n = input.size();
    if (n == 0) return {};
    Batch b = MakeBatch({&input}, config_.features.crop_px);
    auto logits = net_->forward(b.crops, b.geometry, b.kinds, b.proprio, b.pad, b.feasible).contiguous();
    const float* p = logits.data_ptr<float>();
    return std::vector<float>(p, p + n * n * NumRelations());
  }
  const LtpConfig& config() const override { return config_; }
  const learning::CheckpointMeta& meta() const override { return meta_; }
  int64_t num_parameters() const override { return learning::CountParameters(*net_); }
  LtpNet& net() { return net_; }

 private:
  LtpConfig config_;
  learning::CheckpointMeta meta_;
  LtpNet net_;
};

}  // namespace

std::unique_ptr<LtpPredictor> LtpPredictor::Create(const LtpConfig& config, uint64_t seed) {
  torch::manual_seed(seed);
  learning::CheckpointMeta meta;
  meta.model = "ltp";
  meta.config_yaml = config.yaml;
  meta.input_shape = LtpInputShape(config.features);
  return std::make_unique<TorchLtpPredictor>(config, meta);
}

std::unique_ptr<LtpPredictor> LtpPredictor::Load(const std::string& path, const LtpFeatureConfig* expected) {
  const learning::CheckpointMeta meta = learning::ReadCheckpointMeta(path);
  LtpConfig config;
  try {
    config = LtpConfigFromYaml(meta.config_yaml, path + " (stored config)");
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string(e.what()));
  }
  learning::RequireCompatible(meta, "ltp", LtpInputShape(config.features), "", path);
  if (expected != nullptr) learning::RequireCompatible(meta, "ltp", LtpInputShape(*expected), "", path);
  auto p = std::make_unique<TorchLtpPredictor>(config, meta);
  learning::LoadCheckpoint(path, *p->net(), nullptr);
  p->net()->eval();
  return p;
}

void SetNumThreads(int threads) { torch::set_num_threads(std::max(1, threads)); }

std::string HashExamples(const std::vector<LtpExample>& train, const std::vector<LtpExample>& val) {
  learning::Fnv1a h;
  for (const auto* set : {&train, &val}) {
    const int64_t count = static_cast<int64_t>(set->size());
    h.Update(&count, sizeof count);
    for (const auto& e : *set) {
      h.Update(&e.demo, sizeof e.demo);
      for (const auto& l : e.input.labels) h.Update(l.data(), l.size() + 1);
      h.UpdateVector(e.input.crops);
      h.UpdateVector(e.input.geometry);
      h.Update(&e.input.gripper_width_m, sizeof e.input.gripper_width_m);
      for (const auto& l : e.labels) {
        const int v[3] = {l.subject, l.object, l.code};
        h.Update(v, sizeof v);
      }
    }
  }
  return h.Hex();
}

LtpTrainResult TrainLtp(const LtpConfig& config, const std::vector<LtpExample>& train,
                        const std::vector<LtpExample>& val, const std::string& commit, const std::string& out_dir,
                        int64_t stop_after_steps) {
  torch::set_num_threads(config.training.threads);
  torch::manual_seed(config.training.seed);
  LtpNet net(config.network);
  learning::CheckpointMeta meta;
  meta.model = "ltp";
  meta.config_yaml = config.yaml;
  meta.data_hash = HashExamples(train, val);
  meta.commit = commit;
  meta.input_shape = LtpInputShape(config.features);
  LtpTask task(net, config.features.crop_px, train, val, config.training.batch_size);
  const auto s = learning::RunTraining(task, config.training, meta, out_dir, stop_after_steps);
  learning::WriteTrainedModel(out_dir, meta.model, *net);
  LtpTrainResult r;
  r.steps = s.steps;
  r.samples_per_s = s.samples_per_s;
  r.resumed = s.resumed;
  r.val_accuracy = learning::FinalValidation(s, "val_accuracy");
  return r;
}

}  // namespace tts::relation
