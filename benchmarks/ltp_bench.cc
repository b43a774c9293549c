// One LTP relation check (issue 11: <= 3 ms for 8 instances on one core): the network alone,
// and perception + features + network from two 128x128 views. Untrained weights: the cost
// does not depend on them.

#include <random>

#include <benchmark/benchmark.h>

#include "controllers/tts/perception/perception_stand_in.h"
#include "controllers/tts/relation/ltp_model.h"

namespace {

using namespace tts;

// Two 128x128 views with `n` square instances of 12x12 px at depth 1 m.
std::vector<robots::CameraFrame> Views(int n) {
  std::vector<robots::CameraFrame> views(2);
  for (auto& f : views) {
    f.rgb = robots::RgbImage(128, 128);
    f.depth_m = robots::DepthImage(128, 128);
    f.segmentation = robots::SegmentationImage(128, 128);
    f.K = {128, 128, 110.0, 110.0, 64.0, 64.0};
    for (int k = 0; k < n; ++k) {
      const int u0 = 4 + (k % 4) * 30, v0 = 10 + (k / 4) * 40;
      for (int v = v0; v < v0 + 12; ++v)
        for (int u = u0; u < u0 + 12; ++u) {
          f.segmentation.at(u, v) = static_cast<uint16_t>(k + 1);
          f.depth_m.at(u, v) = 1.0f;
          f.rgb.at(u, v, 0) = static_cast<uint8_t>(30 * k);
        }
    }
  }
  return views;
}

perception::LabelMap Labels(int n) {
  perception::LabelMap m;
  m[1] = "gripper";
  for (int k = 1; k < n; ++k) m[static_cast<uint16_t>(k + 1)] = "object_" + std::to_string(k);
  return m;
}

relation::LtpConfig DefaultConfig() {
  return relation::LoadLtpConfig(std::string(TTS_SOURCE_DIR) + "/controllers/configs/ltp.yaml");
}

void BM_LtpNetwork(benchmark::State& state) {
  relation::SetNumThreads(1);
  auto ltp = relation::LtpPredictor::Create(DefaultConfig(), 1);
  const int n = static_cast<int>(state.range(0));
  const auto views = Views(n);
  perception::PerceptionStandIn p({}, 1);
  const auto labels = Labels(n);
  const auto input = relation::BuildLtpInput(views, {p.Perceive(views[0], labels), p.Perceive(views[1], labels)}, 0.04,
                                             ltp->config().features);
  for (auto _ : state) benchmark::DoNotOptimize(ltp->Logits(input));
  state.counters["params"] = static_cast<double>(ltp->num_parameters());
}
BENCHMARK(BM_LtpNetwork)->Arg(8)->Unit(benchmark::kMillisecond);

void BM_LtpCheck(benchmark::State& state) {
  relation::SetNumThreads(1);
  auto ltp = relation::LtpPredictor::Create(DefaultConfig(), 1);
  const int n = static_cast<int>(state.range(0));
  const auto views = Views(n);
  perception::PerceptionStandIn p({}, 1);
  const auto labels = Labels(n);
  for (auto _ : state) {
    const auto input = relation::BuildLtpInput(views, {p.Perceive(views[0], labels), p.Perceive(views[1], labels)},
                                               0.04, ltp->config().features);
    benchmark::DoNotOptimize(ltp->Logits(input));
  }
}
BENCHMARK(BM_LtpCheck)->Arg(8)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
