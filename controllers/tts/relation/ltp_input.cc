#include "controllers/tts/relation/ltp_input.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "common/relations/vocabulary.h"

namespace tts::relation {

InstanceKind KindOfLabel(const std::string& label) {
  if (label == relations::kGripper) return InstanceKind::kGripper;
  if (label == relations::kLeftPan) return InstanceKind::kLeftPan;
  if (label == relations::kRightPan) return InstanceKind::kRightPan;
  return InstanceKind::kObject;
}

int LtpInput::index_of(const std::string& label) const {
  const auto it = std::find(labels.begin(), labels.end(), label);
  return it == labels.end() ? -1 : static_cast<int>(it - labels.begin());
}

std::vector<int64_t> LtpInputShape(const LtpFeatureConfig& config) {
  return {kNumViews, kCropChannels, config.crop_px, kGeometrySize,
          static_cast<int64_t>(relations::Vocabulary().size())};
}

std::vector<uint8_t> FeasibilityMask(const std::vector<std::string>& labels) {
  const size_t n = labels.size(), R = relations::Vocabulary().size();
  std::vector<uint8_t> mask(n * n * R, 0);
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = 0; j < n; ++j) {
      if (i == j || labels[j] == relations::kGripper) continue;  // nothing relates to itself or holds the gripper
      const auto kind = relations::KindOf(labels[i], labels[j]);
      // A pan is only ever in the scale relation, with the other pan.
      const bool i_pan =
          KindOfLabel(labels[i]) == InstanceKind::kLeftPan || KindOfLabel(labels[i]) == InstanceKind::kRightPan;
      const bool j_pan =
          KindOfLabel(labels[j]) == InstanceKind::kLeftPan || KindOfLabel(labels[j]) == InstanceKind::kRightPan;
      if (kind != relations::PairKind::kScale && i_pan) continue;
      if (kind == relations::PairKind::kGripperObject && j_pan) continue;
      for (const auto& r : relations::Feasible(kind)) mask[(i * n + j) * R + relations::Code(r)] = 1;
    }
  }
  return mask;
}

namespace {

void FillView(const robots::CameraFrame& frame, const perception::InstanceView& inst, const LtpFeatureConfig& cfg,
              float* crop, float* geo) {
  const int W = inst.mask.width, H = inst.mask.height;
  // Geometry.
  double sx = 0, sy = 0, sz = 0, zmin = 1e30, zmax = -1e30;
  int n3 = 0;
  const auto& K = frame.K;
  const bool has_depth = !frame.depth_m.empty() && K.fx > 0 && K.fy > 0;
  if (has_depth) {
    for (int v = inst.v0; v < inst.v1; ++v) {
      for (int u = inst.u0; u < inst.u1; ++u) {
        if (!inst.mask.at(u, v)) continue;
        const double d = frame.depth_m.at(u, v);
        if (d <= 0) continue;
        // Pixel centre at +0.5 (docs/dataset.md); the intrinsics are of the stored size.
        const Eigen::Vector3d p_cam((u + 0.5 - K.cx) / K.fx * d, (v + 0.5 - K.cy) / K.fy * d, d);
        const Eigen::Vector3d p = frame.world_T_cam * p_cam;
        sx += p.x();
        sy += p.y();
        sz += p.z();
        zmin = std::min(zmin, p.z());
        zmax = std::max(zmax, p.z());
        ++n3;
      }
    }
  }
  geo[0] = 1.0f;
  geo[1] = static_cast<float>(inst.u0) / W;
  geo[2] = static_cast<float>(inst.v0) / H;
  geo[3] = static_cast<float>(inst.u1) / W;
  geo[4] = static_cast<float>(inst.v1) / H;
  geo[5] = static_cast<float>(std::sqrt(static_cast<double>(inst.pixels) / (W * H)));
  geo[6] = static_cast<float>(inst.depth_mean_m);
  geo[7] = static_cast<float>(inst.depth_min_m);
  geo[8] = static_cast<float>(inst.depth_max_m);
  geo[9] = static_cast<float>(10.0 * inst.depth_std_m);
  if (n3 > 0) {
    geo[10] = static_cast<float>(sx / n3);
    geo[11] = static_cast<float>(sy / n3);
    geo[12] = static_cast<float>(sz / n3);
    geo[13] = static_cast<float>(zmin);
    geo[14] = static_cast<float>(zmax);
  }
  // Masked crop: the box grown by the margin, made square, sampled at pixel centres.
  const double bw = inst.u1 - inst.u0, bh = inst.v1 - inst.v0;
  const double side = std::max(bw, bh) * (1.0 + 2.0 * cfg.margin);
  const double cu = 0.5 * (inst.u0 + inst.u1), cv = 0.5 * (inst.v0 + inst.v1);
  const int C = cfg.crop_px;
  const size_t plane = static_cast<size_t>(C) * C;
  for (int y = 0; y < C; ++y) {
    for (int x = 0; x < C; ++x) {
      const int u = static_cast<int>(std::floor(cu - side / 2 + (x + 0.5) * side / C));
      const int v = static_cast<int>(std::floor(cv - side / 2 + (y + 0.5) * side / C));
      if (u < 0 || v < 0 || u >= W || v >= H || !inst.mask.at(u, v)) continue;
      const size_t k = static_cast<size_t>(y) * C + x;
      if (!frame.rgb.empty()) {
        for (int c = 0; c < 3; ++c) crop[c * plane + k] = frame.rgb.at(u, v, c) / 255.0f;
      }
      crop[3 * plane + k] = 1.0f;
    }
  }
}

}  // namespace

LtpInput BuildLtpInput(const std::vector<robots::CameraFrame>& views,
                       const std::vector<std::vector<perception::InstanceView>>& instances, double gripper_width_m,
                       const LtpFeatureConfig& config) {
  if (views.size() != kNumViews || instances.size() != kNumViews) {
    throw std::invalid_argument("LTP input: expected " + std::to_string(kNumViews) + " views, got " +
                                std::to_string(views.size()) + " frames and " + std::to_string(instances.size()) +
                                " instance lists");
  }
  if (config.crop_px < 4) throw std::invalid_argument("LTP input: crop_px must be >= 4");
  LtpInput in;
  in.crop_px = config.crop_px;
  in.gripper_width_m = static_cast<float>(gripper_width_m);
  std::map<std::string, int> index;
  for (const auto& view : instances) {
    for (const auto& inst : view) index.emplace(inst.label, 0);
  }
  for (auto& [label, i] : index) {
    i = static_cast<int>(in.labels.size());
    in.labels.push_back(label);
    in.kinds.push_back(static_cast<int>(KindOfLabel(label)));
  }
  const size_t n = in.labels.size();
  const size_t crop_size = static_cast<size_t>(kCropChannels) * config.crop_px * config.crop_px;
  in.crops.assign(n * kNumViews * crop_size, 0.0f);
  in.geometry.assign(n * kNumViews * kGeometrySize, 0.0f);
  for (int k = 0; k < kNumViews; ++k) {
    for (const auto& inst : instances[k]) {
      if (inst.pixels <= 0) continue;
      const size_t i = index.at(inst.label);
      FillView(views[k], inst, config, &in.crops[(i * kNumViews + k) * crop_size],
               &in.geometry[(i * kNumViews + k) * kGeometrySize]);
    }
  }
  in.feasible = FeasibilityMask(in.labels);
  return in;
}

}  // namespace tts::relation
