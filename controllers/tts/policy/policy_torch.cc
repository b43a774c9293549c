// LibTorch implementation of the Action Policy (policy/policy_model.h). The only file of the
// policy that includes torch headers.

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <torch/torch.h>

#include "controllers/tts/learning/train_loop_torch.h"
#include "controllers/tts/policy/policy_model.h"

namespace tts::policy {
namespace {

constexpr int kEncoderChannels = 64;
// Per chunk step with reference frames: 3 offsets of 3 (from the TCP, x, y), 3 weights' logits,
// rotation (6), opening (1).
constexpr int kReferenceHeadSize = 9 + 3 + 6 + 1;
// Per step with output: anchored (anchored_waypoint.h), for C classes (NumAnchorClasses): C
// offsets of 3, C class logits, cos 2d and sin 2d, opening.
int AnchoredHeadSize(int classes) { return 4 * classes + 3; }

// A batch of B examples; the two views are rows 2e and 2e+1 of the per-view tensors.
struct Batch {
  torch::Tensor image;    // [2B,5,P,P]: RGB in [-0.5, 0.5], masks 0/1
  torch::Tensor proprio;  // [B,kProprioSize]
  torch::Tensor subgoal;  // [B,S]
  torch::Tensor track;    // [2B,Q*H*3], undefined without the prior
  torch::Tensor objects;  // [B,2*kObjectFeatures], undefined without object_estimates
  torch::Tensor target;   // [B,K*StepSize], training and validation only
};

void CheckInput(const PolicyInput& in, const PolicyNetworkConfig& c) {
  const size_t P = static_cast<size_t>(c.image_px);
  if (in.image_px != c.image_px || in.images.size() != kNumViews * P * P * kImageChannels)
    throw std::invalid_argument("policy: images are " + std::to_string(in.image_px) + " px, the policy takes " +
                                std::to_string(c.image_px));
  if (in.proprio.size() != static_cast<size_t>(kProprioSize) || in.subgoal.size() != static_cast<size_t>(SubgoalSize()))
    throw std::invalid_argument("policy: proprioception or subgoal of the wrong size");
  const size_t track = static_cast<size_t>(kNumViews) * c.track_points * c.track_horizon * kTrackChannels;
  if (c.track_prior && in.track.size() != track)
    throw std::invalid_argument("policy: the track prior has " + std::to_string(in.track.size()) + " numbers, expected " +
                                std::to_string(track));
  if (c.object_estimates && in.objects.size() != 2 * static_cast<size_t>(kObjectFeatures))
    throw std::invalid_argument("policy: the object estimates have " + std::to_string(in.objects.size()) +
                                " numbers, expected " + std::to_string(2 * kObjectFeatures));
}

Batch MakeBatch(const std::vector<const PolicyInput*>& inputs, const std::vector<const PolicyExample*>* examples,
                const PolicyNetworkConfig& c) {
  const int64_t B = static_cast<int64_t>(inputs.size()), P = c.image_px;
  const int64_t plane = P * P, S = SubgoalSize();
  const int64_t T = static_cast<int64_t>(c.track_points) * c.track_horizon * kTrackChannels;
  Batch b;
  auto image = torch::empty({2 * B, kImageChannels, P, P});
  auto proprio = torch::empty({B, kProprioSize});
  auto subgoal = torch::empty({B, S});
  float* ip = image.data_ptr<float>();
  for (int64_t e = 0; e < B; ++e) {
    const PolicyInput& in = *inputs[e];
    CheckInput(in, c);
    for (int v = 0; v < kNumViews; ++v) {
      const uint8_t* src = &in.images[v * plane * kImageChannels];
      float* dst = ip + (2 * e + v) * kImageChannels * plane;
      for (int64_t i = 0; i < plane; ++i) {
        for (int ch = 0; ch < 3; ++ch) dst[ch * plane + i] = src[i * kImageChannels + ch] / 255.0f - 0.5f;
        dst[3 * plane + i] = src[i * kImageChannels + 3] ? 1.0f : 0.0f;
        dst[4 * plane + i] = src[i * kImageChannels + 4] ? 1.0f : 0.0f;
      }
    }
    std::copy(in.proprio.begin(), in.proprio.end(), proprio.data_ptr<float>() + e * kProprioSize);
    std::copy(in.subgoal.begin(), in.subgoal.end(), subgoal.data_ptr<float>() + e * S);
  }
  b.image = image;
  b.proprio = proprio;
  b.subgoal = subgoal;
  if (c.track_prior) {
    auto track = torch::empty({2 * B, T});
    for (int64_t e = 0; e < B; ++e)
      std::copy(inputs[e]->track.begin(), inputs[e]->track.end(), track.data_ptr<float>() + 2 * e * T);
    b.track = track;
  }
  if (c.object_estimates) {
    auto objects = torch::empty({B, 2 * kObjectFeatures});
    for (int64_t e = 0; e < B; ++e)
      std::copy(inputs[e]->objects.begin(), inputs[e]->objects.end(), objects.data_ptr<float>() + e * 2 * kObjectFeatures);
    b.objects = objects;
  }
  if (examples) {
    const int64_t A = static_cast<int64_t>(c.chunk) * StepSize(c);
    auto target = torch::empty({B, A});
    for (int64_t e = 0; e < B; ++e) {
      const auto& t = (*examples)[e]->target;
      if (static_cast<int64_t>(t.size()) != A) throw std::invalid_argument("policy: a target of the wrong size");
      std::copy(t.begin(), t.end(), target.data_ptr<float>() + e * A);
    }
    b.target = target;
  }
  return b;
}

torch::nn::Sequential Mlp(int64_t in, int64_t hidden, int64_t out) {
  return torch::nn::Sequential(torch::nn::Linear(in, hidden), torch::nn::GELU(), torch::nn::Linear(hidden, out));
}

struct PolicyNetImpl : torch::nn::Module {
  explicit PolicyNetImpl(const PolicyNetworkConfig& c) : cfg(c) {
    const int64_t d = c.width;
    namespace nn = torch::nn;
    // 128 px: stride 4 patches, then two stride-2 convolutions to an 8 x 8 map.
    encoder = register_module(
        "encoder", nn::Sequential(nn::Conv2d(nn::Conv2dOptions(kImageChannels, 16, 4).stride(4)), nn::ReLU(),
                                  nn::Conv2d(nn::Conv2dOptions(16, 32, 3).stride(2).padding(1)), nn::ReLU(),
                                  nn::Conv2d(nn::Conv2dOptions(32, kEncoderChannels, 3).stride(2).padding(1)),
                                  nn::ReLU()));
    const int64_t side = c.image_px / 16;
    image_fc = register_module("image_fc", nn::Linear(c.image_pool == "mean" ? kEncoderChannels
                                                                                : kEncoderChannels * side * side,
                                                      d));
    view_emb = register_parameter("view_emb", torch::randn({kNumViews, d}) * 0.02);
    proprio_in = register_module("proprio_in", Mlp(kProprioSize, d, d));
    subgoal_in = register_module("subgoal_in", Mlp(SubgoalSize(), 2 * d, d));
    action_token = register_parameter("action_token", torch::randn({d}) * 0.02);
    type_emb = register_parameter("type_emb", torch::randn({5, d}) * 0.02);
    if (c.track_prior) {
      track_in =
          register_module("track_in", Mlp(static_cast<int64_t>(c.track_points) * c.track_horizon * kTrackChannels, 2 * d, d));
    }
    if (c.object_estimates) objects_in = register_module("objects_in", Mlp(2 * kObjectFeatures, 2 * d, d));
    auto layer = nn::TransformerEncoderLayerOptions(d, c.heads).dim_feedforward(c.feedforward).dropout(c.dropout);
    transformer =
        register_module("transformer", nn::TransformerEncoder(nn::TransformerEncoderOptions(layer, c.layers)));
    const int64_t head_in = c.track_prior ? 3 * d : d;
    const int64_t per_step =
        c.output == "anchored" ? AnchoredHeadSize(NumAnchorClasses(c.grip_classes))
        : c.reference_frames   ? kReferenceHeadSize
                               : kActionSize;
    head = register_module("head", Mlp(head_in, 2 * d, static_cast<int64_t>(c.chunk) * per_step));
  }

  torch::Tensor forward(const Batch& b) {
    const int64_t B = b.proprio.size(0), d = cfg.width;
    auto features = encoder->forward(b.image);  // [2B,C,8,8]
    features = cfg.image_pool == "mean" ? features.mean({2, 3}) : features.flatten(1);
    auto img = image_fc(features).view({B, kNumViews, d}) + view_emb;  // [B,2,d]
    std::vector<torch::Tensor> tokens = {img, (proprio_in->forward(b.proprio) + type_emb[0]).unsqueeze(1),
                                         (subgoal_in->forward(b.subgoal) + type_emb[1]).unsqueeze(1)};
    torch::Tensor track;
    if (cfg.track_prior) {
      track = track_in->forward(b.track).view({B, kNumViews, d}) + view_emb + type_emb[2];  // [B,2,d]
      tokens.push_back(track);
    }
    if (cfg.object_estimates) tokens.push_back((objects_in->forward(b.objects) + type_emb[4]).unsqueeze(1));
    tokens.push_back((action_token + type_emb[3]).expand({B, 1, d}));
    auto seq = torch::cat(tokens, 1);                               // [B,S,d]
    auto h = transformer->forward(seq.transpose(0, 1)).transpose(0, 1);  // [B,S,d]
    auto act = h.select(1, h.size(1) - 1);                          // [B,d]
    // The action token fused with the track prior again.
    if (cfg.track_prior) act = torch::cat({act, track.flatten(1)}, 1);
    auto out = head->forward(act);  // [B,K*per_step]
    if (!cfg.reference_frames) return out;  // [B,K*10] or, anchored, [B,K*AnchoredHeadSize]
    // Each step's position: the weighted sum of (TCP + d0), (x + d1), (y + d2), all relative to
    // the TCP; x and y from the subgoal numbers (or the object estimates), left out where not
    // perceived.
    const int64_t K = cfg.chunk;
    out = out.view({B, K, kReferenceHeadSize});
    torch::Tensor x, y, seen;
    if (cfg.object_estimates) {
      const int64_t F = kObjectFeatures;
      x = b.objects.slice(1, 1, 4);
      y = b.objects.slice(1, F + 1, F + 4);
      seen = torch::stack({b.objects.select(1, 0), b.objects.select(1, F)}, 1) > 0.5;  // [B,2]
    } else {
      x = b.subgoal.slice(1, kSubgoalRelativeOffset, kSubgoalRelativeOffset + 3);
      y = b.subgoal.slice(1, kSubgoalRelativeOffset + 3, kSubgoalRelativeOffset + 6);
      seen = b.subgoal.slice(1, kSubgoalRelativeOffset + 6, kSubgoalRelativeOffset + 8) > 0.5;  // [B,2]
    }
    auto refs = torch::stack({torch::zeros_like(x), x, y}, 1).unsqueeze(1);                         // [B,1,3,3]
    auto pos = refs + out.slice(2, 0, 9).view({B, K, 3, 3});                                           // [B,K,3,3]
    auto available = torch::cat({torch::ones({B, 1}, torch::kBool), seen}, 1).unsqueeze(1);          // [B,1,3]
    auto logits = out.slice(2, 9, 12).masked_fill(available.logical_not(), -1e9);
    auto w = torch::softmax(logits, 2).unsqueeze(3);                                                  // [B,K,3,1]
    auto position = (w * pos).sum(2);                                                                 // [B,K,3]
    return torch::cat({position, out.slice(2, 12, kReferenceHeadSize)}, 2).view({B, K * kActionSize});
  }

  PolicyNetworkConfig cfg;
  torch::nn::Sequential encoder{nullptr}, proprio_in{nullptr}, subgoal_in{nullptr}, track_in{nullptr},
      objects_in{nullptr}, head{nullptr};
  torch::nn::Linear image_fc{nullptr};
  torch::nn::TransformerEncoder transformer{nullptr};
  torch::Tensor view_emb, action_token, type_emb;
};
TORCH_MODULE(PolicyNet);

// output: anchored. The head's numbers per step are [B,K,AnchoredHeadSize(C)]; the classes'
// logits, with the classes of anchors not perceived left out: [B,K,C].
torch::Tensor AnchorLogits(const torch::Tensor& head, const Batch& b, int classes) {
  const int64_t B = head.size(0), F = kObjectFeatures;
  auto seen = torch::stack({torch::ones({B}, torch::kBool), b.objects.select(1, 0) > 0.5, b.objects.select(1, F) > 0.5},
                           1);  // [B,3], the anchors
  if (classes > kNumAnchors) seen = torch::cat({seen, seen.slice(1, 1, 3)}, 1);  // classes 3, 4: x, y
  seen = seen.unsqueeze(1);                                                       // [B,1,C]
  return head.slice(2, 3 * classes, 4 * classes).masked_fill(seen.logical_not(), -1e9);
}

// The offset of the given class per step: [B,K,3].
torch::Tensor AnchorOffset(const torch::Tensor& head, const torch::Tensor& cls, int classes) {
  const int64_t B = head.size(0), K = head.size(1);
  const auto offsets = head.slice(2, 0, 3 * classes).view({B, K, classes, 3});
  return offsets.gather(2, cls.view({B, K, 1, 1}).expand({B, K, 1, 3})).squeeze(2);
}

// Cross-entropy of the class plus the L2 losses of the labelled class's offset, the yaw's
// (cos, sin) and the opening.
torch::Tensor AnchoredLoss(const torch::Tensor& out, const Batch& b, int classes) {
  const int64_t B = out.size(0), C = classes;
  const auto head = out.view({B, -1, AnchoredHeadSize(classes)});
  const int64_t K = head.size(1);
  const auto target = b.target.view({B, K, kAnchoredSize});
  const auto cls = target.select(2, 0).round().to(torch::kLong);  // [B,K]
  const auto ce =
      torch::nn::functional::cross_entropy(AnchorLogits(head, b, classes).reshape({B * K, C}), cls.reshape({B * K}));
  return ce + torch::mse_loss(AnchorOffset(head, cls, classes), target.slice(2, 1, 4)) +
         torch::mse_loss(head.slice(2, 4 * C, 4 * C + 2), target.slice(2, 4, 6)) +
         torch::mse_loss(head.select(2, 4 * C + 2), target.select(2, 6));
}

// The prediction per step (anchored_waypoint.h's kAnchoredSize numbers): the most likely class
// and its offset, the yaw's (cos, sin), the opening. [B,K,kAnchoredSize].
// `allowed` (per anchor; empty: all) leaves out more classes, but never every one: with none
// allowed and perceived the mask is ignored.
torch::Tensor AnchoredPrediction(const torch::Tensor& out, const Batch& b, int classes,
                                 const std::vector<bool>& allowed = {}) {
  const int64_t B = out.size(0), C = classes;
  const auto head = out.view({B, -1, AnchoredHeadSize(classes)});
  auto logits = AnchorLogits(head, b, classes);
  if (!allowed.empty()) {
    if (allowed.size() != kNumAnchors) throw std::invalid_argument("anchors_allowed: expected 3 flags (TCP, x, y)");
    auto keep = torch::ones({C}, torch::kBool);
    for (int c = 0; c < C; ++c) keep[c] = static_cast<bool>(allowed[AnchorOfClass(c)]);
    const auto masked = logits.masked_fill(keep.logical_not().view({1, 1, C}), -1e9);
    // Some class allowed and perceived in every step: else the perceived ones alone.
    if ((masked.amax(2) > -1e8).all().item<bool>()) logits = masked;
  }
  const auto cls = logits.argmax(2);  // [B,K]
  return torch::cat({cls.to(torch::kFloat).unsqueeze(2), AnchorOffset(head, cls, classes), head.slice(2, 4 * C, 4 * C + 3)},
                    2);
}

void Augment(Batch& b, const PolicyAugmentConfig& a) {
  if (a.shift_px > 0) {
    const int64_t BV = b.image.size(0);
    auto shifts = torch::randint(-a.shift_px, a.shift_px + 1, {BV, 2}, torch::kInt64);
    const int64_t* sp = shifts.data_ptr<int64_t>();
    std::vector<torch::Tensor> imgs;
    for (int64_t r = 0; r < BV; ++r) {
      imgs.push_back(learning::ShiftImage(b.image[r], sp[2 * r], sp[2 * r + 1]));
    }
    b.image = torch::stack(imgs);
  }
  if (a.proprio_noise > 0) {
    b.proprio = b.proprio + torch::randn_like(b.proprio) * a.proprio_noise;
    b.subgoal = b.subgoal + torch::randn_like(b.subgoal) * a.proprio_noise;
    if (b.objects.defined()) {
      // Noise on the estimates, not on the seen flags.
      auto noise = torch::randn_like(b.objects) * a.proprio_noise;
      noise.select(1, 0).zero_();
      noise.select(1, kObjectFeatures).zero_();
      b.objects = b.objects + noise;
    }
  }
}

class PolicyTask final : public learning::TrainTask {
 public:
  PolicyTask(PolicyNet net, const PolicyConfig& config, const std::vector<PolicyExample>& train,
             const std::vector<PolicyExample>& val)
      : net_(net), config_(config), train_(train), val_(val) {}
  torch::nn::Module& module() override { return *net_; }
  int64_t num_train() const override { return static_cast<int64_t>(train_.size()); }

  torch::Tensor Loss(const std::vector<int64_t>& batch) override {
    std::vector<const PolicyExample*> ex;
    std::vector<const PolicyInput*> in;
    for (int64_t i : batch) {
      ex.push_back(&train_[i]);
      in.push_back(&train_[i].input);
    }
    Batch b = MakeBatch(in, &ex, config_.network);
    Augment(b, config_.augment);
    if (config_.network.output == "anchored") return AnchoredLoss(net_->forward(b), b, classes());
    return torch::mse_loss(net_->forward(b), b.target);
  }

  std::map<std::string, double> Validate() override {
    if (val_.empty()) return {};
    if (config_.network.output == "anchored") return ValidateAnchored();
    double loss = 0, pos = 0, grip = 0;
    int64_t n = 0, batches = 0;
    const size_t bs = static_cast<size_t>(config_.training.batch_size);
    for (size_t b0 = 0; b0 < val_.size(); b0 += bs) {
      const Batch b = ValidationBatch(b0, bs);
      const int64_t B = b.proprio.size(0);
      const auto out = net_->forward(b);
      loss += torch::mse_loss(out, b.target).item<double>();
      ++batches;
      // The first chunk step's position error (m) and opening error (m).
      const auto diff = (out - b.target).slice(1, 0, kActionSize);
      pos += (diff.slice(1, 0, 3).norm(2, 1) / kPositionScale).sum().item<double>();
      grip += (diff.select(1, 9).abs() / kPositionScale).sum().item<double>();
      n += B;
    }
    return {{"val_loss", loss / std::max<int64_t>(batches, 1)},
            {"val_position_error_m", pos / std::max<int64_t>(n, 1)},
            {"val_opening_error_m", grip / std::max<int64_t>(n, 1)}};
  }

 private:
  int classes() const { return NumAnchorClasses(config_.network.grip_classes); }
  // The validation examples [b0, b0 + bs) as a batch.
  Batch ValidationBatch(size_t b0, size_t bs) const {
    std::vector<const PolicyExample*> ex;
    std::vector<const PolicyInput*> in;
    for (size_t i = b0; i < std::min(val_.size(), b0 + bs); ++i) {
      ex.push_back(&val_[i]);
      in.push_back(&val_[i].input);
    }
    return MakeBatch(in, &ex, config_.network);
  }

  // output: anchored: the first step's position error (m: the chosen anchor plus its offset
  // against the labelled one's), yaw error (degrees, modulo a half turn), opening error (m) and
  // how often the anchor is the labelled one; for the position and the yaw also over the
  // examples labelled against x (the grasps and the moves towards them).
  std::map<std::string, double> ValidateAnchored() {
    double loss = 0, pos = 0, yaw = 0, grip = 0, hits = 0, pos_x = 0, yaw_x = 0;
    int64_t n = 0, n_x = 0, batches = 0;
    const size_t bs = static_cast<size_t>(config_.training.batch_size);
    for (size_t b0 = 0; b0 < val_.size(); b0 += bs) {
      const Batch b = ValidationBatch(b0, bs);
      const int64_t B = b.proprio.size(0);
      const auto out = net_->forward(b);
      loss += AnchoredLoss(out, b, classes()).item<double>();
      ++batches;
      const auto pred = AnchoredPrediction(out, b, classes()).select(1, 0).contiguous();              // [B,7]
      const auto target = b.target.view({B, -1, kAnchoredSize}).select(1, 0).contiguous();  // [B,7]
      for (int64_t e = 0; e < B; ++e) {
        // Both decoded against the anchors as perceived, relative to the TCP (the errors do not
        // depend on where the TCP is).
        const Anchors anchors = AnchorsOf(Eigen::Isometry3d::Identity(), val_[b0 + static_cast<size_t>(e)].input.objects);
        const float* p = pred.data_ptr<float>() + e * kAnchoredSize;
        const float* t = target.data_ptr<float>() + e * kAnchoredSize;
        const PolicyAction wp = DecodeAnchored(anchors, p), wt = DecodeAnchored(anchors, t);
        const double e_pos = (wp.base_T_tcp_target.translation() - wt.base_T_tcp_target.translation()).norm();
        const double e_yaw = std::abs(std::remainder(TcpYaw(wp.base_T_tcp_target.rotation()) -
                                                         TcpYaw(wt.base_T_tcp_target.rotation()),
                                                     M_PI)) * (180.0 / M_PI);
        pos += e_pos;
        yaw += e_yaw;
        if (AnchorOfClass(static_cast<int>(std::lround(t[0]))) == kAnchorX) {
          pos_x += e_pos;
          yaw_x += e_yaw;
          ++n_x;
        }
        grip += std::abs(p[6] - t[6]) / kPositionScale;
        hits += std::lround(p[0]) == std::lround(t[0]);
      }
      n += B;
    }
    const double N = static_cast<double>(std::max<int64_t>(n, 1)), NX = static_cast<double>(std::max<int64_t>(n_x, 1));
    return {{"val_loss", loss / std::max<int64_t>(batches, 1)},
            {"val_position_error_m", pos / N},
            {"val_yaw_error_deg", yaw / N},
            {"val_opening_error_m", grip / N},
            {"val_anchor_accuracy", hits / N},
            {"val_accuracy", hits / N},  // the curve's accuracy column: the anchor's
            {"val_at_x_position_error_m", pos_x / NX},
            {"val_at_x_yaw_error_deg", yaw_x / NX}};
  }

  PolicyNet net_;
  const PolicyConfig& config_;
  const std::vector<PolicyExample>& train_;
  const std::vector<PolicyExample>& val_;
};

class TorchActionPolicy final : public ActionPolicy {
 public:
  TorchActionPolicy(PolicyConfig config, learning::CheckpointMeta meta)
      : config_(std::move(config)), meta_(std::move(meta)), net_(config_.network) {
    net_->eval();
  }
  std::vector<float> Predict(const PolicyInput& input) override {
    c10::InferenceMode inference;
    const Batch b = MakeBatch({&input}, nullptr, config_.network);
    auto out = net_->forward(b);
    if (config_.network.output == "anchored")
      out = AnchoredPrediction(out, b, NumAnchorClasses(config_.network.grip_classes), input.anchors_allowed);
    out = out.contiguous();
    return std::vector<float>(out.data_ptr<float>(), out.data_ptr<float>() + out.numel());
  }
  const PolicyConfig& config() const override { return config_; }
  const learning::CheckpointMeta& meta() const override { return meta_; }
  int64_t num_parameters() const override { return learning::CountParameters(*net_); }
  PolicyNet& net() { return net_; }

 private:
  PolicyConfig config_;
  learning::CheckpointMeta meta_;
  PolicyNet net_;
};

}  // namespace

std::unique_ptr<ActionPolicy> ActionPolicy::Create(const PolicyConfig& config, uint64_t seed) {
  torch::manual_seed(seed);
  learning::CheckpointMeta meta;
  meta.model = "policy";
  meta.config_yaml = config.yaml;
  meta.input_shape = PolicyInputShape(config.network);
  return std::make_unique<TorchActionPolicy>(config, meta);
}

std::unique_ptr<ActionPolicy> ActionPolicy::Load(const std::string& path) {
  const learning::CheckpointMeta meta = learning::ReadCheckpointMeta(path);
  if (meta.model != "policy")
    throw std::runtime_error(path + ": model is '" + meta.model + "', expected the action policy ('policy')");
  const PolicyConfig config = PolicyConfigFromYaml(meta.config_yaml, path + " (stored config)");
  learning::RequireCompatible(meta, "policy", PolicyInputShape(config.network), "", path);
  auto p = std::make_unique<TorchActionPolicy>(config, meta);
  learning::LoadCheckpoint(path, *p->net(), nullptr);
  p->net()->eval();
  return p;
}

std::string HashPolicyExamples(const std::vector<PolicyExample>& train, const std::vector<PolicyExample>& val) {
  learning::Fnv1a h;
  for (const auto* set : {&train, &val}) {
    const int64_t count = static_cast<int64_t>(set->size());
    h.Update(&count, sizeof count);
    for (const auto& e : *set) {
      h.Update(&e.demo, sizeof e.demo);
      h.Update(&e.frame, sizeof e.frame);
      h.UpdateVector(e.input.images);
      h.UpdateVector(e.input.proprio);
      h.UpdateVector(e.input.subgoal);
      h.UpdateVector(e.input.track);
      h.UpdateVector(e.input.objects);
      h.UpdateVector(e.target);
    }
  }
  return h.Hex();
}

PolicyTrainResult TrainPolicy(const PolicyConfig& config, const std::vector<PolicyExample>& train,
                              const std::vector<PolicyExample>& val, const std::string& data_hash,
                              const std::string& commit, const std::string& out_dir, int64_t stop_after_steps) {
  torch::set_num_threads(config.training.threads);
  torch::manual_seed(config.training.seed);
  PolicyNet net(config.network);
  learning::CheckpointMeta meta;
  meta.model = "policy";
  meta.config_yaml = config.yaml;
  meta.data_hash = data_hash;
  meta.commit = commit;
  meta.input_shape = PolicyInputShape(config.network);
  PolicyTask task(net, config, train, val);
  const auto s = learning::RunTraining(task, config.training, meta, out_dir, stop_after_steps);
  learning::WriteTrainedModel(out_dir, meta.model, *net);
  PolicyTrainResult r;
  r.steps = s.steps;
  r.samples_per_s = s.samples_per_s;
  r.resumed = s.resumed;
  r.val_loss = learning::FinalValidation(s, "val_loss");
  r.val_position_error_m = learning::FinalValidation(s, "val_position_error_m");
  return r;
}

}  // namespace tts::policy
