#include "controllers/tts/relation/verifier_input.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/relations/vocabulary.h"

namespace tts::relation {

int VerifierInput::num_feasible() const {
  return static_cast<int>(std::count_if(feasible.begin(), feasible.end(), [](uint8_t f) { return f != 0; }));
}

std::vector<int64_t> VerifierInputShape(const VerifierFeatureConfig& config) {
  return {kNumViews, kVerifierChannels, config.crop_px, kGeometrySize,
          static_cast<int64_t>(relations::Vocabulary().size())};
}

namespace {

const perception::InstanceView* Find(const std::vector<perception::InstanceView>& view, const std::string& label) {
  for (const auto& inst : view) {
    if (inst.label == label && inst.pixels > 0) return &inst;
  }
  return nullptr;
}

void FillPairView(const robots::CameraFrame& frame, const perception::InstanceView* a,
                  const perception::InstanceView* b, const VerifierFeatureConfig& cfg, uint8_t* crop) {
  if (a == nullptr && b == nullptr) return;
  int u0 = 1 << 30, v0 = 1 << 30, u1 = -1, v1 = -1;
  double depth_sum = 0;
  int depth_n = 0;
  for (const auto* inst : {a, b}) {
    if (inst == nullptr) continue;
    u0 = std::min(u0, inst->u0);
    v0 = std::min(v0, inst->v0);
    u1 = std::max(u1, inst->u1);
    v1 = std::max(v1, inst->v1);
    if (inst->depth_mean_m > 0) {
      depth_sum += inst->depth_mean_m;
      ++depth_n;
    }
  }
  const double centre_depth = depth_n ? depth_sum / depth_n : 0.0;
  const perception::Mask& any_mask = (a != nullptr ? a : b)->mask;
  const int W = any_mask.width, H = any_mask.height;
  const double side = std::max(u1 - u0, v1 - v0) * (1.0 + 2.0 * cfg.margin);
  const double cu = 0.5 * (u0 + u1), cv = 0.5 * (v0 + v1);
  const int C = cfg.crop_px;
  const size_t plane = static_cast<size_t>(C) * C;
  for (int y = 0; y < C; ++y) {
    for (int x = 0; x < C; ++x) {
      const int u = static_cast<int>(std::floor(cu - side / 2 + (x + 0.5) * side / C));
      const int v = static_cast<int>(std::floor(cv - side / 2 + (y + 0.5) * side / C));
      if (u < 0 || v < 0 || u >= W || v >= H) continue;
      const bool in_a = a != nullptr && a->mask.at(u, v);
      const bool in_b = b != nullptr && b->mask.at(u, v);
      if (!in_a && !in_b) continue;
      const size_t k = static_cast<size_t>(y) * C + x;
      if (!frame.rgb.empty()) {
        for (int c = 0; c < 3; ++c) crop[c * plane + k] = frame.rgb.at(u, v, c);
      }
      crop[3 * plane + k] = in_a ? 255 : 0;
      crop[4 * plane + k] = in_b ? 255 : 0;
      if (!frame.depth_m.empty() && centre_depth > 0) {
        const double d = frame.depth_m.at(u, v);
        if (d > 0) {
          const double q = std::round(128.0 + (d - centre_depth) / kVerifierDepthStepM);
          crop[5 * plane + k] = static_cast<uint8_t>(std::clamp(q, 1.0, 255.0));
        }
      }
    }
  }
}

}  // namespace

VerifierInput BuildVerifierInput(const LtpInput& tokens, int i, int j, const std::vector<robots::CameraFrame>& views,
                                 const std::vector<std::vector<perception::InstanceView>>& instances,
                                 const VerifierFeatureConfig& config) {
  const int n = tokens.size();
  if (i < 0 || j < 0 || i >= n || j >= n || i == j) {
    throw std::invalid_argument("verifier input: pair (" + std::to_string(i) + ", " + std::to_string(j) +
                                ") is not an ordered pair of the " + std::to_string(n) + " tokens");
  }
  if (views.size() != kNumViews || instances.size() != kNumViews) {
    throw std::invalid_argument("verifier input: expected " + std::to_string(kNumViews) + " views, got " +
                                std::to_string(views.size()) + " frames and " + std::to_string(instances.size()) +
                                " instance lists");
  }
  if (config.crop_px < 8) throw std::invalid_argument("verifier input: crop_px must be >= 8");
  const size_t R = relations::Vocabulary().size();
  VerifierInput in;
  in.crop_px = config.crop_px;
  in.subject = tokens.labels[i];
  in.object = tokens.labels[j];
  in.subject_kind = tokens.kinds[i];
  in.object_kind = tokens.kinds[j];
  in.gripper_width_m = tokens.gripper_width_m;
  const size_t off = (static_cast<size_t>(i) * n + j) * R;
  in.feasible.assign(tokens.feasible.begin() + off, tokens.feasible.begin() + off + R);
  const size_t g = static_cast<size_t>(kNumViews) * kGeometrySize;
  in.geometry.assign(2 * g, 0.0f);
  std::copy(tokens.geometry.begin() + i * g, tokens.geometry.begin() + (i + 1) * g, in.geometry.begin());
  std::copy(tokens.geometry.begin() + j * g, tokens.geometry.begin() + (j + 1) * g, in.geometry.begin() + g);
  const size_t crop_size = static_cast<size_t>(kVerifierChannels) * config.crop_px * config.crop_px;
  in.crops.assign(kNumViews * crop_size, 0);
  for (int k = 0; k < kNumViews; ++k) {
    FillPairView(views[k], Find(instances[k], in.subject), Find(instances[k], in.object), config,
                 &in.crops[k * crop_size]);
  }
  return in;
}

std::vector<uint8_t> VerifierRgb(const VerifierInput& in, int view) {
  const size_t plane = static_cast<size_t>(in.crop_px) * in.crop_px;
  const uint8_t* c = &in.crops.at(static_cast<size_t>(view) * kVerifierChannels * plane);
  std::vector<uint8_t> rgb(plane * 3);
  for (size_t k = 0; k < plane; ++k) {
    for (int ch = 0; ch < 3; ++ch) rgb[k * 3 + ch] = c[ch * plane + k];
  }
  return rgb;
}

std::vector<uint8_t> VerifierMaskOverlay(const VerifierInput& in, int view) {
  const size_t plane = static_cast<size_t>(in.crop_px) * in.crop_px;
  const uint8_t* c = &in.crops.at(static_cast<size_t>(view) * kVerifierChannels * plane);
  std::vector<uint8_t> rgb(plane * 3, 0);
  for (size_t k = 0; k < plane; ++k) {
    rgb[k * 3 + 0] = c[3 * plane + k];
    rgb[k * 3 + 2] = c[4 * plane + k];
  }
  return rgb;
}

}  // namespace tts::relation
