// One full control step of the `tts` controller (issue 13: <= 20 ms median on one core) with
// the committed checkpoints: the planning side (perception stand-in, a relation check every 5th
// step), both views' track prior and the Action Policy. The observations are recorded once from
// the first 10 s of an ss_seen episode run by the controller itself, then replayed, in order,
// into a fresh controller; each iteration is one step. Counters: the median and 90th percentile
// of the steps' times (ms) and the share of steps with a relation check.

#include <algorithm>
#include <chrono>
#include <vector>

#include <benchmark/benchmark.h>

#include "common/config/data_path.h"
#include "controllers/registry.h"
#include "harness/episode/episode_runner.h"
#include "scenarios/scenario_spec.h"

namespace {

using namespace tts;

// Keeps every observation the runner hands the inner controller.
class Recorder final : public controllers::Controller {
 public:
  explicit Recorder(controllers::Controller* inner) : inner_(inner) {}
  controllers::ControllerSpecs specs() const override { return inner_->specs(); }
  void Reset(const controllers::EpisodeInfo& e, const controllers::GroundTruth* gt) override {
    episode = e;
    inner_->Reset(e, gt);
  }
  controllers::Action Step(const controllers::Observation& o, controllers::StepReport* r) override {
    observations.push_back(o);
    return inner_->Step(o, r);
  }
  controllers::EpisodeInfo episode;
  std::vector<controllers::Observation> observations;

 private:
  controllers::Controller* inner_;
};

const Recorder& Recorded() {
  static Recorder* recorder = [] {
    auto made = controllers::MakeConfiguredController("tts", {"", {}});
    auto* r = new Recorder(made.controller.release());
    scenarios::ScenarioSpec spec =
        scenarios::LoadScenario(config::ResolveDataPath("scenarios/settings/ss_seen.yaml"));
    spec.time_limit_s = 10.0;
    episode::RunEpisode(spec, spec.EpisodeSeed(0), r, {});
    return r;
  }();
  return *recorder;
}

void BM_TtsControlStep(benchmark::State& state) {
  const Recorder& rec = Recorded();
  auto made = controllers::MakeConfiguredController("tts", {"", {"torch_threads=1"}});
  controllers::Controller& tts = *made.controller;
  const int check_every = made.settings["check_every_steps"].get<int>();  // the relation checks' cadence
  std::vector<double> ms;
  size_t i = 0;
  for (auto _ : state) {
    if (i % rec.observations.size() == 0) tts.Reset(rec.episode, nullptr);
    controllers::StepReport report;
    const auto t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(tts.Step(rec.observations[i % rec.observations.size()], &report));
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    ++i;
  }
  std::sort(ms.begin(), ms.end());
  state.counters["median_ms"] = ms[ms.size() / 2];
  state.counters["p90_ms"] = ms[ms.size() * 9 / 10];
  state.counters["check_share"] = 1.0 / check_every;
}
BENCHMARK(BM_TtsControlStep)->Unit(benchmark::kMillisecond)->Iterations(300)->Repetitions(3)->ReportAggregatesOnly(true);

}  // namespace

BENCHMARK_MAIN();
