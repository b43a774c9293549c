#include "harness/learn/track_evaluation.h"

#include <cmath>

namespace tts::learn {

void TrackScore::Add(const TrackScore& o) {
  sum_displacement_px += o.sum_displacement_px;
  n_displacement += o.n_displacement;
  sum_final_px += o.sum_final_px;
  n_final += o.n_final;
  visibility_correct += o.visibility_correct;
  n_visibility += o.n_visibility;
  examples += o.examples;
}

void ScoreView(const track::TrackExample& ex, const track::TrackOutput& pred, int view, TrackScore* s) {
  const auto& t = ex.targets[view];
  const auto& p = pred.views[view];
  const int Q = ex.input.views[view].points();
  if (Q == 0) return;
  const int H = static_cast<int>(t.valid.size()) / Q;
  ++s->examples;
  for (int q = 0; q < Q; ++q) {
    int last = -1;
    for (int k = 0; k < H; ++k) {
      const size_t d = static_cast<size_t>(q) * H + k;
      if (!t.valid[d]) continue;
      last = k;
      ++s->n_visibility;
      s->visibility_correct += (p.visible[d] > 0.5f) == (t.visible[d] != 0);
      if (!t.visible[d]) continue;
      const double err = std::hypot(p.uv[2 * d] - t.uv[2 * d], p.uv[2 * d + 1] - t.uv[2 * d + 1]);
      s->sum_displacement_px += err;
      ++s->n_displacement;
    }
    if (last >= 0) {
      const size_t d = static_cast<size_t>(q) * H + last;
      if (t.visible[d]) {
        s->sum_final_px += std::hypot(p.uv[2 * d] - t.uv[2 * d], p.uv[2 * d + 1] - t.uv[2 * d + 1]);
        ++s->n_final;
      }
    }
  }
}

namespace {
track::TrackOutput Extrapolate(const track::TrackExample& ex, int H, bool velocity) {
  track::TrackOutput out;
  for (int v = 0; v < track::kNumViews; ++v) {
    const auto& in = ex.input.views[v];
    const int Q = in.points();
    auto& o = out.views[v];
    o.horizon = H;
    o.points = Q;
    o.uv.resize(static_cast<size_t>(Q) * H * 2);
    o.visible.assign(static_cast<size_t>(Q) * H, 1.0f);
    for (int q = 0; q < Q; ++q) {
      float du = 0, dv = 0;
      if (velocity && ex.prev_valid[v][q]) {
        du = in.uv[2 * q] - ex.prev_uv[v][2 * q];
        dv = in.uv[2 * q + 1] - ex.prev_uv[v][2 * q + 1];
      }
      for (int k = 0; k < H; ++k) {
        const size_t d = static_cast<size_t>(q) * H + k;
        o.uv[2 * d] = in.uv[2 * q] + du * (k + 1);
        o.uv[2 * d + 1] = in.uv[2 * q + 1] + dv * (k + 1);
      }
    }
  }
  return out;
}
}  // namespace

track::TrackOutput ZeroMotion(const track::TrackExample& ex, int H) { return Extrapolate(ex, H, false); }
track::TrackOutput ConstantVelocity(const track::TrackExample& ex, int H) { return Extrapolate(ex, H, true); }

}  // namespace tts::learn
