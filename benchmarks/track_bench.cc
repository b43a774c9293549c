// One Track Predictor prediction for both views (issue 12: <= 10 ms median on one core), at
// the default config (controllers/configs/track.yaml), 32 points per view. Untrained weights:
// the cost does not depend on them.

#include <random>

#include <benchmark/benchmark.h>

#include "controllers/tts/track/track_model.h"

namespace {

using namespace tts;

track::TrackInput Input(const track::TrackConfig& c) {
  std::mt19937 rng(1);
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_real_distribution<float> pos(0.0f, static_cast<float>(c.network.image_px));
  track::TrackInput in;
  const int px = c.network.image_px;
  for (auto& v : in.views) {
    v.rgb.resize(static_cast<size_t>(px) * px * 3);
    for (auto& b : v.rgb) b = static_cast<uint8_t>(byte(rng));
    v.mask_x.assign(static_cast<size_t>(px) * px, 0);
    v.mask_y.assign(static_cast<size_t>(px) * px, 0);
    for (int i = 0; i < 400; ++i) {
      v.mask_x[1000 + i] = 1;
      v.mask_y[9000 + i] = 1;
    }
    for (int q = 0; q < c.network.max_points; ++q) {
      v.uv.push_back(pos(rng));
      v.uv.push_back(pos(rng));
      v.role.push_back(static_cast<int8_t>(q % 2));
      v.present.push_back(1);
    }
  }
  in.relation_from = 3;
  in.relation_to = 0;
  in.instruction = "stack the blocks from bottom to top: red block, yellow block, blue block";
  return in;
}

void BM_TrackPredictBothViews(benchmark::State& state) {
  track::SetTrackThreads(1);
  const auto cfg = track::LoadTrackConfig(std::string(TTS_SOURCE_DIR) + "/controllers/configs/track.yaml");
  auto model = track::TrackPredictor::Create(cfg, 1);
  const auto in = Input(cfg);
  for (auto _ : state) benchmark::DoNotOptimize(model->Predict(in));
  state.counters["params"] = static_cast<double>(model->num_parameters());
}
BENCHMARK(BM_TrackPredictBothViews)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

}  // namespace

BENCHMARK_MAIN();
