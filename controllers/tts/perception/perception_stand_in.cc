#include "controllers/tts/perception/perception_stand_in.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tts::perception {

PerceptionStandIn::PerceptionStandIn(const PerceptionOptions& options, uint64_t seed)
    : options_(options), rng_(seed ^ 0x9e3779b97f4a7c15ull) {
  auto prob = [](double p, const char* name) {
    if (!(p >= 0.0 && p <= 1.0)) {
      throw std::invalid_argument(std::string("perception: ") + name + " must be in [0, 1], got " + std::to_string(p));
    }
  };
  prob(options.miss_probability, "miss_probability");
  prob(options.swap_probability, "swap_probability");
  if (options.min_pixels < 1) throw std::invalid_argument("perception: min_pixels must be >= 1");
}

Mask GrowMask(const Mask& mask, int grow) {
  if (grow == 0) return mask;
  const int r = std::abs(grow);
  const bool dilate = grow > 0;
  // Separable: a square element is a row pass followed by a column pass.
  auto pass = [&](const Mask& in, bool rows) {
    Mask out(in.width, in.height);
    for (int v = 0; v < in.height; ++v) {
      for (int u = 0; u < in.width; ++u) {
        uint8_t acc = dilate ? 0 : 1;
        for (int k = -r; k <= r; ++k) {
          const int uu = rows ? u + k : u, vv = rows ? v : v + k;
          const bool inside = uu >= 0 && vv >= 0 && uu < in.width && vv < in.height;
          const uint8_t x = inside ? in.at(uu, vv) : 0;
          acc = dilate ? std::max(acc, x) : std::min(acc, x);
        }
        out.at(u, v) = acc;
      }
    }
    return out;
  };
  return pass(pass(mask, true), false);
}

void ComputeStatistics(const robots::DepthImage& depth_m, InstanceView* view) {
  const Mask& m = view->mask;
  view->pixels = 0;
  view->u0 = m.width;
  view->v0 = m.height;
  view->u1 = 0;
  view->v1 = 0;
  double sum = 0, sum2 = 0, dmin = 1e30, dmax = 0;
  int with_depth = 0;
  for (int v = 0; v < m.height; ++v) {
    for (int u = 0; u < m.width; ++u) {
      if (!m.at(u, v)) continue;
      ++view->pixels;
      view->u0 = std::min(view->u0, u);
      view->v0 = std::min(view->v0, v);
      view->u1 = std::max(view->u1, u + 1);
      view->v1 = std::max(view->v1, v + 1);
      const double d = depth_m.empty() ? 0.0 : depth_m.at(u, v);
      if (d <= 0) continue;
      ++with_depth;
      sum += d;
      sum2 += d * d;
      dmin = std::min(dmin, d);
      dmax = std::max(dmax, d);
    }
  }
  if (view->pixels == 0) view->u0 = view->v0 = 0;
  if (with_depth > 0) {
    view->depth_mean_m = sum / with_depth;
    view->depth_std_m = std::sqrt(std::max(0.0, sum2 / with_depth - view->depth_mean_m * view->depth_mean_m));
    view->depth_min_m = dmin;
    view->depth_max_m = dmax;
  } else {
    view->depth_mean_m = view->depth_std_m = view->depth_min_m = view->depth_max_m = 0;
  }
}

std::vector<InstanceView> PerceptionStandIn::Perceive(const robots::CameraFrame& frame, const LabelMap& labels) {
  const auto& seg = frame.segmentation;
  if (seg.empty()) {
    throw std::invalid_argument("perception: camera frame '" + frame.name +
                                "' carries no segmentation (set needs_segmentation in the controller's specs)");
  }
  if (!frame.rgb.empty() && (seg.width != frame.rgb.width || seg.height != frame.rgb.height)) {
    throw std::invalid_argument("perception: camera frame '" + frame.name + "': segmentation is " +
                                std::to_string(seg.width) + "x" + std::to_string(seg.height) + ", RGB " +
                                std::to_string(frame.rgb.width) + "x" + std::to_string(frame.rgb.height));
  }
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::vector<InstanceView> out;
  for (const auto& [id, label] : labels) {
    // Draw the miss for every labelled instance, visible or not, so the stream of draws does
    // not depend on what is in view.
    const bool missed = uniform(rng_) < options_.miss_probability;
    InstanceView view;
    view.label = label;
    view.mask = Mask(seg.width, seg.height);
    bool any = false;
    for (size_t i = 0; i < seg.data.size(); ++i) {
      if (seg.data[i] == id) {
        view.mask.data[i] = 1;
        any = true;
      }
    }
    if (!any || missed) continue;
    view.mask = GrowMask(view.mask, options_.mask_grow_px);
    ComputeStatistics(frame.depth_m, &view);
    if (view.pixels < options_.min_pixels) continue;
    out.push_back(std::move(view));
  }
  const double swap_draw = uniform(rng_);
  if (out.size() >= 2 && swap_draw < options_.swap_probability) {
    std::uniform_int_distribution<size_t> pick(0, out.size() - 1);
    const size_t a = pick(rng_);
    size_t b = pick(rng_);
    if (b == a) b = (a + 1) % out.size();
    std::swap(out[a].label, out[b].label);
  }
  return out;
}

}  // namespace tts::perception
