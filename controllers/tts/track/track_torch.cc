// LibTorch implementation of the Track Predictor (track/track_model.h). The only file of the
// track predictor that includes torch headers.

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <torch/torch.h>

#include "common/relations/vocabulary.h"
#include "controllers/tts/learning/train_loop_torch.h"
#include "controllers/tts/track/track_model.h"

namespace tts::track {

namespace {

constexpr int kFourierBands = 8;
constexpr double kDisplacementScale = 8.0;  // px per unit of the head's displacement output
constexpr int kMaskCnnOut = 32;

int NumRelations() { return static_cast<int>(relations::Vocabulary().size()); }

// The tensors of a batch: B examples x 2 views flattened to BV = 2B rows (view = row % 2).
struct Batch {
  torch::Tensor image;      // [BV,3,P,P] in [-0.5, 0.5]
  torch::Tensor masks;      // [BV,2,P,P] 0/1
  torch::Tensor uv;         // [BV,Q,2] px
  torch::Tensor velocity;   // [BV,Q,2] px per step, 0 where unknown
  torch::Tensor vel_known;  // [BV,Q,1] 0/1
  torch::Tensor role;       // [BV,Q] int64
  torch::Tensor pad;        // [BV,Q] bool, true = absent point
  torch::Tensor view;       // [BV] int64
  torch::Tensor rel_from;   // [BV] int64
  torch::Tensor rel_to;     // [BV] int64
  torch::Tensor words;      // [BV,buckets]
  // Targets (training and validation only).
  torch::Tensor t_uv, t_visible, t_valid;  // [BV,Q,H,2], [BV,Q,H], [BV,Q,H] (float)
};

struct TrackNetImpl : torch::nn::Module {
  explicit TrackNetImpl(const TrackNetworkConfig& c) : cfg(c) {
    const int d = c.width;
    const int grid = c.image_px / c.patch_px;
    patch = register_module("patch", torch::nn::Conv2d(torch::nn::Conv2dOptions(3, d, c.patch_px).stride(c.patch_px)));
    patch_pos = register_parameter("patch_pos", torch::randn({grid * grid, d}) * 0.02);
    mask_token = register_parameter("mask_token", torch::zeros({d}));
    view_emb = register_module("view_emb", torch::nn::Embedding(kNumViews, d));
    point_in = register_module("point_in", torch::nn::Linear(2 + 4 * kFourierBands + (c.velocity_input ? 3 : 0), d));
    if (c.conditioning == Conditioning::kTriplet) {
      // Each patch's share of mask x and mask y, added to its image token.
      mask_patch = register_module("mask_patch",
                                   torch::nn::Conv2d(torch::nn::Conv2dOptions(2, d, c.patch_px).stride(c.patch_px)));
      // One token per mask: two stride-8/4 convolutions down to a 4x4 map, then a linear layer.
      mask_conv1 = register_module("mask_conv1", torch::nn::Conv2d(torch::nn::Conv2dOptions(1, 16, 8).stride(8)));
      mask_conv2 =
          register_module("mask_conv2", torch::nn::Conv2d(torch::nn::Conv2dOptions(16, kMaskCnnOut, 4).stride(4)));
      const int side = c.image_px / 32;
      mask_fc = register_module("mask_fc", torch::nn::Linear(kMaskCnnOut * side * side, d));
      role_emb = register_module("role_emb", torch::nn::Embedding(2, d));
      from_emb = register_module("from_emb", torch::nn::Embedding(NumRelations(), d));
      to_emb = register_module("to_emb", torch::nn::Embedding(NumRelations(), d));
    } else {
      words_fc = register_module("words_fc", torch::nn::Linear(c.vocabulary_buckets, d));
    }
    auto layer =
        torch::nn::TransformerEncoderLayerOptions(d, c.heads).dim_feedforward(c.feedforward).dropout(c.dropout);
    encoder = register_module("encoder",
                              torch::nn::TransformerEncoder(torch::nn::TransformerEncoderOptions(layer, c.layers)));
    head1 = register_module("head1", torch::nn::Linear(d, d));
    head2 = register_module("head2", torch::nn::Linear(d, 3 * c.horizon));
    // Auxiliary heads.
    recon = register_module("recon", torch::nn::Linear(d, 3 * c.patch_px * c.patch_px));
    rel1 = register_module("rel1", torch::nn::Linear(2 * c.horizon + 2, d));
    rel2 = register_module("rel2", torch::nn::Linear(d, NumRelations()));
  }

  struct Out {
    torch::Tensor disp;        // [BV,Q,H,2] px
    torch::Tensor vis_logit;   // [BV,Q,H]
    torch::Tensor patch_out;   // [BV,G,d] encoder output at the patch tokens
    torch::Tensor rel_logits;  // [BV,R] r' from the predicted tracks
  };

  // hide: [BV,G] bool, patches replaced by the mask token (training's reconstruction), or undefined.
  Out forward(const Batch& b, const torch::Tensor& hide) {
    const int64_t BV = b.image.size(0), Q = b.uv.size(1), H = cfg.horizon;
    auto img_tok = patch(b.image).flatten(2).transpose(1, 2);  // [BV,G,d]
    if (cfg.conditioning == Conditioning::kTriplet) img_tok = img_tok + mask_patch(b.masks).flatten(2).transpose(1, 2);
    img_tok = img_tok + patch_pos.unsqueeze(0);
    if (hide.defined()) img_tok = torch::where(hide.unsqueeze(2), mask_token.view({1, 1, -1}), img_tok);
    const int64_t G = img_tok.size(1);

    auto uvn = b.uv / static_cast<double>(cfg.image_px) * 2.0 - 1.0;  // [-1, 1]
    std::vector<torch::Tensor> feats{uvn};
    for (int k = 0; k < kFourierBands; ++k) {
      auto a = uvn * (M_PI * std::pow(2.0, k));
      feats.push_back(torch::sin(a));
      feats.push_back(torch::cos(a));
    }
    if (cfg.velocity_input) {
      feats.push_back(b.velocity / kDisplacementScale);
      feats.push_back(b.vel_known);
    }
    auto pt_tok = point_in(torch::cat(feats, 2));  // [BV,Q,d]

    std::vector<torch::Tensor> cond;
    if (cfg.conditioning == Conditioning::kTriplet) {
      pt_tok = pt_tok + role_emb(b.role);
      auto m = b.masks.reshape({BV * 2, 1, cfg.image_px, cfg.image_px});
      auto mt = mask_fc(torch::relu(mask_conv2(torch::relu(mask_conv1(m)))).flatten(1)).reshape({BV, 2, -1});
      mt = mt + role_emb->weight.unsqueeze(0);
      cond.push_back(mt);
      cond.push_back((from_emb(b.rel_from) + to_emb(b.rel_to)).unsqueeze(1));
    } else {
      cond.push_back(words_fc(b.words).unsqueeze(1));
    }
    auto cond_tok = torch::cat(cond, 1);
    const int64_t C = cond_tok.size(1);
    auto tokens = torch::cat({img_tok, cond_tok, pt_tok}, 1) + view_emb(b.view).unsqueeze(1);
    auto pad = torch::cat({torch::zeros({BV, G + C}, torch::kBool), b.pad}, 1);
    auto h = encoder->forward(tokens.transpose(0, 1), torch::Tensor(), pad).transpose(0, 1);  // [BV,S,d]

    auto hp = h.narrow(1, G + C, Q);
    auto o = head2(torch::gelu(head1(hp))).reshape({BV, Q, H, 3});
    Out out;
    out.disp = o.narrow(3, 0, 2) * kDisplacementScale;
    if (cfg.velocity_input) {
      // A residual on constant velocity: step k (1..H) starts from k times the last step's motion.
      auto steps = torch::arange(1, H + 1, torch::kFloat).view({1, 1, H, 1});
      out.disp = out.disp + b.velocity.unsqueeze(2) * steps;
    }
    out.vis_logit = o.select(3, 2);
    out.patch_out = h.narrow(1, 0, G);
    // r' from the predicted tracks alone (their displacements and the points' roles).
    auto role1h = torch::one_hot(b.role, 2).to(torch::kFloat);
    auto pf = torch::relu(rel1(torch::cat({(out.disp / kDisplacementScale).reshape({BV, Q, 2 * H}), role1h}, 2)));
    auto keep = b.pad.logical_not().to(torch::kFloat).unsqueeze(2);
    auto pooled = (pf * keep).sum(1) / keep.sum(1).clamp_min(1.0);
    out.rel_logits = rel2(pooled);
    return out;
  }

  TrackNetworkConfig cfg;
  torch::nn::Conv2d patch{nullptr}, mask_patch{nullptr}, mask_conv1{nullptr}, mask_conv2{nullptr};
  torch::Tensor patch_pos, mask_token;
  torch::nn::Embedding view_emb{nullptr}, role_emb{nullptr}, from_emb{nullptr}, to_emb{nullptr};
  torch::nn::Linear point_in{nullptr}, mask_fc{nullptr}, words_fc{nullptr}, head1{nullptr}, head2{nullptr},
      recon{nullptr}, rel1{nullptr}, rel2{nullptr};
  torch::nn::TransformerEncoder encoder{nullptr};
};
TORCH_MODULE(TrackNet);

// Rows of inputs (and targets, when `examples` is given) as tensors.
Batch MakeBatch(const std::vector<const TrackInput*>& inputs, const std::vector<const TrackExample*>* examples,
                const TrackNetworkConfig& c) {
  const int64_t B = static_cast<int64_t>(inputs.size()), BV = B * kNumViews, P = c.image_px, Q = c.max_points,
                H = c.horizon, pixels = P * P;
  Batch b;
  auto image_u8 = torch::empty({BV, P, P, 3}, torch::kUInt8);
  auto masks_u8 = torch::zeros({BV, 2, P, P}, torch::kUInt8);
  b.uv = torch::zeros({BV, Q, 2});
  b.velocity = torch::zeros({BV, Q, 2});
  b.vel_known = torch::zeros({BV, Q, 1});
  float* velp = b.velocity.data_ptr<float>();
  float* vkp = b.vel_known.data_ptr<float>();
  b.role = torch::zeros({BV, Q}, torch::kInt64);
  b.pad = torch::ones({BV, Q}, torch::kBool);
  b.view = torch::empty({BV}, torch::kInt64);
  b.rel_from = torch::empty({BV}, torch::kInt64);
  b.rel_to = torch::empty({BV}, torch::kInt64);
  const bool language = c.conditioning == Conditioning::kLanguage;
  b.words = torch::zeros({BV, language ? c.vocabulary_buckets : 1});
  uint8_t* ip = image_u8.data_ptr<uint8_t>();
  uint8_t* mp = masks_u8.data_ptr<uint8_t>();
  float* up = b.uv.data_ptr<float>();
  int64_t* rp = b.role.data_ptr<int64_t>();
  bool* pp = b.pad.data_ptr<bool>();
  float* wp = b.words.data_ptr<float>();
  int64_t* vw = b.view.data_ptr<int64_t>();
  int64_t* rf = b.rel_from.data_ptr<int64_t>();
  int64_t* rt = b.rel_to.data_ptr<int64_t>();
  float *tup = nullptr, *tvp = nullptr, *tkp = nullptr;
  if (examples != nullptr) {
    b.t_uv = torch::zeros({BV, Q, H, 2});
    b.t_visible = torch::zeros({BV, Q, H});
    b.t_valid = torch::zeros({BV, Q, H});
    tup = b.t_uv.data_ptr<float>();
    tvp = b.t_visible.data_ptr<float>();
    tkp = b.t_valid.data_ptr<float>();
  }
  for (int64_t e = 0; e < B; ++e) {
    const TrackInput& in = *inputs[e];
    CheckTrackInput(in, c.image_px);
    std::vector<float> bag;
    if (language) bag = BagOfWords(in.instruction, c.vocabulary_buckets);
    for (int v = 0; v < kNumViews; ++v) {
      const int64_t r = e * kNumViews + v;
      const auto& w = in.views[v];
      const int64_t q = w.points();
      if (q > Q) {
        throw std::invalid_argument(std::string("track input, view ") + kViewNames[v] + ": " + std::to_string(q) +
                                    " points, the model takes at most " + std::to_string(Q));
      }
      std::copy(w.rgb.begin(), w.rgb.end(), ip + r * pixels * 3);
      std::copy(w.mask_x.begin(), w.mask_x.end(), mp + (r * 2) * pixels);
      std::copy(w.mask_y.begin(), w.mask_y.end(), mp + (r * 2 + 1) * pixels);
      for (int64_t i = 0; i < q; ++i) {
        up[(r * Q + i) * 2] = w.uv[2 * i];
        up[(r * Q + i) * 2 + 1] = w.uv[2 * i + 1];
        rp[r * Q + i] = w.role[i];
        pp[r * Q + i] = w.present[i] == 0;
        if (!w.velocity_known.empty() && w.velocity_known[i] != 0 && w.present[i] != 0) {
          velp[(r * Q + i) * 2] = w.velocity[2 * i];
          velp[(r * Q + i) * 2 + 1] = w.velocity[2 * i + 1];
          vkp[r * Q + i] = 1.0f;
        }
      }
      vw[r] = v;
      rf[r] = in.relation_from;
      rt[r] = in.relation_to;
      if (language) std::copy(bag.begin(), bag.end(), wp + r * c.vocabulary_buckets);
      if (examples != nullptr) {
        const auto& t = (*examples)[e]->targets[v];
        const int64_t hq = static_cast<int64_t>(t.visible.size()) / std::max<int64_t>(q, 1);
        if (q > 0 && hq != H) throw std::invalid_argument("track example: targets have another horizon");
        for (int64_t i = 0; i < q; ++i) {
          for (int64_t k = 0; k < H; ++k) {
            const int64_t s = i * H + k, d = (r * Q + i) * H + k;
            tup[d * 2] = t.uv[s * 2];
            tup[d * 2 + 1] = t.uv[s * 2 + 1];
            tvp[d] = t.visible[s];
            tkp[d] = (t.valid[s] != 0 && w.present[i] != 0) ? 1.0f : 0.0f;
          }
        }
      }
    }
  }
  b.image = image_u8.permute({0, 3, 1, 2}).to(torch::kFloat).div(255.0).sub(0.5);
  b.masks = masks_u8.to(torch::kFloat);
  return b;
}

// Colour jitter and small shifts, drawn from LibTorch's generator (reseeded every step).
void Augment(Batch& b, const TrackAugmentConfig& a) {
  const int64_t BV = b.image.size(0);
  if (a.colour_jitter > 0) {
    auto contrast = 1.0 + (torch::rand({BV, 1, 1, 1}) * 2 - 1) * a.colour_jitter;
    auto bright = (torch::rand({BV, 1, 1, 1}) * 2 - 1) * (a.colour_jitter * 0.5);
    auto mean = b.image.mean({1, 2, 3}, true);
    b.image = ((b.image - mean) * contrast + mean + bright).clamp(-0.5, 0.5);
  }
  if (a.shift_px > 0) {
    auto shifts = torch::randint(-a.shift_px, a.shift_px + 1, {BV, 2}, torch::kInt64);
    const int64_t* sp = shifts.data_ptr<int64_t>();
    std::vector<torch::Tensor> imgs, masks;
    for (int64_t r = 0; r < BV; ++r) {
      const int64_t du = sp[2 * r], dv = sp[2 * r + 1];
      imgs.push_back(learning::ShiftImage(b.image[r], du, dv));
      masks.push_back(learning::ShiftImage(b.masks[r], du, dv));
    }
    b.image = torch::stack(imgs);
    b.masks = torch::stack(masks);
    auto d = shifts.to(torch::kFloat);  // (du, dv) per row
    b.uv = b.uv + d.unsqueeze(1);
    if (b.t_uv.defined()) b.t_uv = b.t_uv + d.view({BV, 1, 1, 2});
  }
}

struct LossParts {
  torch::Tensor total;
  double position = 0, visibility = 0;
  double sum_error_px = 0;  // over valid, visible steps
  int64_t n_error = 0;
  int64_t vis_correct = 0, n_vis = 0;
};

LossParts Losses(TrackNet& net, const Batch& b, const TrackConfig& c, bool training) {
  torch::Tensor hide;
  const int64_t BV = b.image.size(0);
  const int grid = c.network.image_px / c.network.patch_px;
  const bool recon = training && c.aux.reconstruction_weight > 0 && c.aux.patch_mask_ratio > 0;
  if (recon) hide = torch::rand({BV, grid * grid}) < c.aux.patch_mask_ratio;
  const auto out = net->forward(b, hide);
  auto pred = b.uv.unsqueeze(2) + out.disp;  // [BV,Q,H,2]
  auto seen = b.t_valid * b.t_visible;
  auto err = (pred - b.t_uv).norm(2, 3);  // px
  // L1 on the positions in units of 8 px (ADE's measure; a smooth L1 left ~3 px errors in its
  // flat quadratic part).
  auto pos = (pred - b.t_uv).abs().sum(3) / kDisplacementScale;
  const auto n_seen = seen.sum().clamp_min(1.0);
  auto l_pos = (pos * seen).sum() / n_seen;
  auto bce = torch::nn::functional::binary_cross_entropy_with_logits(
      out.vis_logit, b.t_visible,
      torch::nn::functional::BinaryCrossEntropyWithLogitsFuncOptions().reduction(torch::kNone));
  auto l_vis = (bce * b.t_valid).sum() / b.t_valid.sum().clamp_min(1.0);
  LossParts p;
  p.total = l_pos + l_vis;
  if (recon) {
    // The hidden patches' pixels from the encoder's output there.
    const int64_t ps = c.network.patch_px;
    auto target = b.image.unfold(2, ps, ps)
                      .unfold(3, ps, ps)  // [BV,3,g,g,ps,ps]
                      .permute({0, 2, 3, 1, 4, 5})
                      .reshape({BV, grid * grid, 3 * ps * ps});
    auto se = (net->recon(out.patch_out) - target).pow(2).mean(2);
    auto h = hide.to(torch::kFloat);
    p.total = p.total + c.aux.reconstruction_weight * (se * h).sum() / h.sum().clamp_min(1.0);
  }
  if (c.aux.relation_weight > 0) {
    p.total = p.total + c.aux.relation_weight * torch::nn::functional::cross_entropy(out.rel_logits, b.rel_to);
  }
  p.position = l_pos.item<double>();
  p.visibility = l_vis.item<double>();
  p.sum_error_px = (err * seen).sum().item<double>();
  p.n_error = static_cast<int64_t>(seen.sum().item<double>());
  auto vis_pred = out.vis_logit.gt(0).to(torch::kFloat);
  p.vis_correct = static_cast<int64_t>((vis_pred.eq(b.t_visible).to(torch::kFloat) * b.t_valid).sum().item<double>());
  p.n_vis = static_cast<int64_t>(b.t_valid.sum().item<double>());
  return p;
}

class TrackTask final : public learning::TrainTask {
 public:
  TrackTask(TrackNet net, const TrackConfig& config, const std::vector<TrackExample>& train,
            const std::vector<TrackExample>& val)
      : net_(net), config_(config), train_(train), val_(val) {}
  torch::nn::Module& module() override { return *net_; }
  int64_t num_train() const override { return static_cast<int64_t>(train_.size()); }

  torch::Tensor Loss(const std::vector<int64_t>& batch) override {
    std::vector<const TrackExample*> ex;
    std::vector<const TrackInput*> in;
    for (int64_t i : batch) {
      ex.push_back(&train_[i]);
      in.push_back(&train_[i].input);
    }
    Batch b = MakeBatch(in, &ex, config_.network);
    Augment(b, config_.augment);
    return Losses(net_, b, config_, true).total;
  }

  std::map<std::string, double> Validate() override {
    if (val_.empty()) return {};
    double loss = 0, err = 0;
    int64_t n_err = 0, vis_ok = 0, n_vis = 0, batches = 0;
    const size_t bs = static_cast<size_t>(config_.training.batch_size);
    for (size_t b0 = 0; b0 < val_.size(); b0 += bs) {
      std::vector<const TrackExample*> ex;
      std::vector<const TrackInput*> in;
      for (size_t i = b0; i < std::min(val_.size(), b0 + bs); ++i) {
        ex.push_back(&val_[i]);
        in.push_back(&val_[i].input);
      }
      const Batch b = MakeBatch(in, &ex, config_.network);
      const LossParts p = Losses(net_, b, config_, false);
      loss += p.position + p.visibility;
      ++batches;
      err += p.sum_error_px;
      n_err += p.n_error;
      vis_ok += p.vis_correct;
      n_vis += p.n_vis;
    }
    return {{"val_loss", loss / std::max<int64_t>(batches, 1)},
            {"val_accuracy", static_cast<double>(vis_ok) / std::max<int64_t>(n_vis, 1)},
            {"val_ade_px", err / std::max<int64_t>(n_err, 1)}};
  }

 private:
  TrackNet net_;
  const TrackConfig& config_;
  const std::vector<TrackExample>& train_;
  const std::vector<TrackExample>& val_;
};

class TorchTrackPredictor final : public TrackPredictor {
 public:
  TorchTrackPredictor(TrackConfig config, learning::CheckpointMeta meta)
      : config_(std::move(config)), meta_(std::move(meta)), net_(config_.network) {
    net_->eval();
  }
  TrackOutput Predict(const TrackInput& input) override { return PredictBatch({&input}).front(); }
  std::vector<TrackOutput> PredictBatch(const std::vector<const TrackInput*>& inputs) override {
    c10::InferenceMode inference;
    std::vector<TrackOutput> outs(inputs.size());
    if (inputs.empty()) return outs;
    const Batch b = MakeBatch(inputs, nullptr, config_.network);
    const auto o = net_->forward(b, torch::Tensor());
    const auto uv = (b.uv.unsqueeze(2) + o.disp).contiguous();
    const auto vis = torch::sigmoid(o.vis_logit).contiguous();
    const int64_t Q = config_.network.max_points, H = config_.network.horizon;
    const float* up = uv.data_ptr<float>();
    const float* vp = vis.data_ptr<float>();
    for (size_t e = 0; e < inputs.size(); ++e) {
      for (int v = 0; v < kNumViews; ++v) {
        const int64_t r = static_cast<int64_t>(e) * kNumViews + v;
        const int q = inputs[e]->views[v].points();
        auto& w = outs[e].views[v];
        w.horizon = static_cast<int>(H);
        w.points = q;
        w.uv.assign(up + r * Q * H * 2, up + (r * Q + q) * H * 2);
        w.visible.assign(vp + r * Q * H, vp + (r * Q + q) * H);
      }
    }
    return outs;
  }
  const TrackConfig& config() const override { return config_; }
  const learning::CheckpointMeta& meta() const override { return meta_; }
  int64_t num_parameters() const override { return learning::CountParameters(*net_); }
  TrackNet& net() { return net_; }

 private:
  TrackConfig config_;
  learning::CheckpointMeta meta_;
  TrackNet net_;
};

}  // namespace

std::unique_ptr<TrackPredictor> TrackPredictor::Create(const TrackConfig& config, uint64_t seed) {
  torch::manual_seed(seed);
  learning::CheckpointMeta meta;
  meta.model = ModelName(config);
  meta.config_yaml = config.yaml;
  meta.input_shape = TrackInputShape(config.network);
  return std::make_unique<TorchTrackPredictor>(config, meta);
}

std::unique_ptr<TrackPredictor> TrackPredictor::Load(const std::string& path, const TrackConfig* expected) {
  const learning::CheckpointMeta meta = learning::ReadCheckpointMeta(path);
  if (meta.model != "track" && meta.model != "track_language") {
    throw std::runtime_error(path + ": model is '" + meta.model + "', expected a track predictor ('track' or " +
                             "'track_language')");
  }
  const TrackConfig config = TrackConfigFromYaml(meta.config_yaml, path + " (stored config)");
  learning::RequireCompatible(meta, ModelName(config), TrackInputShape(config.network), "", path);
  if (expected != nullptr) {
    learning::RequireCompatible(meta, ModelName(*expected), TrackInputShape(expected->network), "", path);
  }
  auto p = std::make_unique<TorchTrackPredictor>(config, meta);
  learning::LoadCheckpoint(path, *p->net(), nullptr);
  p->net()->eval();
  return p;
}

std::string HashTrackExamples(const std::vector<TrackExample>& train, const std::vector<TrackExample>& val) {
  learning::Fnv1a h;
  for (const auto* set : {&train, &val}) {
    const int64_t count = static_cast<int64_t>(set->size());
    h.Update(&count, sizeof count);
    for (const auto& e : *set) {
      h.Update(&e.demo, sizeof e.demo);
      const int rel[2] = {e.input.relation_from, e.input.relation_to};
      h.Update(rel, sizeof rel);
      h.Update(e.input.instruction.data(), e.input.instruction.size());
      for (int v = 0; v < kNumViews; ++v) {
        const auto& w = e.input.views[v];
        h.UpdateVector(w.rgb);
        h.UpdateVector(w.mask_x);
        h.UpdateVector(w.mask_y);
        h.UpdateVector(w.uv);
        h.UpdateVector(w.role);
        h.UpdateVector(w.present);
        h.UpdateVector(w.velocity);
        h.UpdateVector(w.velocity_known);
        h.UpdateVector(e.targets[v].uv);
        h.UpdateVector(e.targets[v].visible);
        h.UpdateVector(e.targets[v].valid);
      }
    }
  }
  return h.Hex();
}

TrackTrainResult TrainTrack(const TrackConfig& config, const std::vector<TrackExample>& train,
                            const std::vector<TrackExample>& val, const std::string& commit, const std::string& out_dir,
                            int64_t stop_after_steps) {
  torch::set_num_threads(config.training.threads);
  torch::manual_seed(config.training.seed);
  TrackNet net(config.network);
  learning::CheckpointMeta meta;
  meta.model = ModelName(config);
  meta.config_yaml = config.yaml;
  meta.data_hash = HashTrackExamples(train, val);
  meta.commit = commit;
  meta.input_shape = TrackInputShape(config.network);
  TrackTask task(net, config, train, val);
  const auto s = learning::RunTraining(task, config.training, meta, out_dir, stop_after_steps);
  learning::WriteTrainedModel(out_dir, meta.model, *net);
  TrackTrainResult r;
  r.steps = s.steps;
  r.samples_per_s = s.samples_per_s;
  r.resumed = s.resumed;
  r.val_ade_px = learning::FinalValidation(s, "val_ade_px");
  return r;
}

void SetTrackThreads(int threads) { torch::set_num_threads(std::max(1, threads)); }

}  // namespace tts::track
