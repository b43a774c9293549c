// One call of the learned verifier (issue 11: "verifier call measured"): features of one pair
// from two 128x128 views (the pair's 64x64 crops) and the network, and the network alone for
// one pair and for a batch of 8 pairs (what one only_verifier check of a small scene asks).
// Untrained weights: the cost does not depend on them.

#include <benchmark/benchmark.h>

#include "controllers/tts/perception/perception_stand_in.h"
#include "controllers/tts/relation/ltp_model.h"
#include "controllers/tts/relation/verifier_model.h"

namespace {

using namespace tts;

// Two 128x128 views with a gripper and `n - 1` objects, 12x12 px each, at depth 1 m.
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

struct Scene {
  std::vector<robots::CameraFrame> views = Views(8);
  std::vector<std::vector<perception::InstanceView>> instances;
  relation::LtpInput tokens;
  Scene() {
    perception::PerceptionStandIn p({}, 1);
    perception::LabelMap m{{1, "gripper"}};
    for (int k = 1; k < 8; ++k) m[static_cast<uint16_t>(k + 1)] = "object_" + std::to_string(k);
    for (const auto& v : views) instances.push_back(p.Perceive(v, m));
    relation::LtpFeatureConfig f;
    f.crop_px = 8;
    tokens = relation::BuildLtpInput(views, instances, 0.04, f);
  }
};

std::unique_ptr<relation::LearnedVerifier> Default() {
  relation::SetNumThreads(1);
  return relation::LearnedVerifier::Create(
      relation::LoadVerifierConfig(std::string(TTS_SOURCE_DIR) + "/controllers/configs/verifier.yaml"), 1);
}

void BM_VerifierCall(benchmark::State& state) {
  auto v = Default();
  Scene s;
  for (auto _ : state) {
    const auto in = relation::BuildVerifierInput(s.tokens, 1, 2, s.views, s.instances, v->features());
    benchmark::DoNotOptimize(v->Verify({in}));
  }
  state.counters["params"] = static_cast<double>(v->num_parameters());
}
BENCHMARK(BM_VerifierCall)->Unit(benchmark::kMillisecond);

void BM_VerifierNetwork(benchmark::State& state) {
  auto v = Default();
  Scene s;
  std::vector<relation::VerifierInput> batch;
  for (int k = 0; k < state.range(0); ++k) {
    batch.push_back(
        relation::BuildVerifierInput(s.tokens, 1 + k % 7, 1 + (k + 1) % 7, s.views, s.instances, v->features()));
  }
  for (auto _ : state) benchmark::DoNotOptimize(v->Logits(batch));
}
BENCHMARK(BM_VerifierNetwork)->Arg(1)->Arg(8)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
