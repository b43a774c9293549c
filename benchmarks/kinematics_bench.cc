// FK, Jacobian and IK of the Panda (panda_link0 → panda_tcp). The IK benchmark runs the
// table-top target set of the tests (tests/robots/kinematics/kinematics_test_util.h) and
// reports the median, p90 and max time of one solve besides Google Benchmark's mean.

#include <algorithm>
#include <chrono>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "robots/kinematics/inverse_kinematics.h"
#include "robots/kinematics/kinematic_chain.h"
#include "tests/robots/kinematics/kinematics_test_util.h"

namespace tts::robots {
namespace {

const KinematicChain& PandaChain() {
  static const KinematicChain chain(kinematics_test::Panda(), "panda_link0", "panda_tcp");
  return chain;
}

std::vector<Eigen::VectorXd> RandomConfigurations(int count) {
  std::mt19937_64 rng(3);
  std::vector<Eigen::VectorXd> qs;
  for (int i = 0; i < count; ++i) qs.push_back(kinematics_test::RandomQ(PandaChain(), &rng));
  return qs;
}

void BM_FK(benchmark::State& state) {
  const std::vector<Eigen::VectorXd> qs = RandomConfigurations(256);
  size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(PandaChain().FK(qs[k++ & 255]));
  }
}
BENCHMARK(BM_FK);

void BM_JointFrames(benchmark::State& state) {
  const std::vector<Eigen::VectorXd> qs = RandomConfigurations(256);
  std::vector<Eigen::Isometry3d> frames;
  size_t k = 0;
  for (auto _ : state) {
    PandaChain().JointFrames(qs[k++ & 255], &frames);
    benchmark::DoNotOptimize(frames.data());
  }
}
BENCHMARK(BM_JointFrames);

void BM_FKAndJacobian(benchmark::State& state) {
  const std::vector<Eigen::VectorXd> qs = RandomConfigurations(256);
  Eigen::Isometry3d base_T_tcp;
  Matrix6Xd jacobian(6, 7);
  size_t k = 0;
  for (auto _ : state) {
    PandaChain().FKAndJacobian(qs[k++ & 255], &base_T_tcp, &jacobian);
    benchmark::DoNotOptimize(jacobian.data());
  }
}
BENCHMARK(BM_FKAndJacobian);

// One solve per iteration, cycling through the target set, seeded from the ready pose.
void BM_IK(benchmark::State& state) {
  const InverseKinematics ik(PandaChain());
  const std::vector<kinematics_test::Target> targets = kinematics_test::TableTopTargets(PandaChain(), 1000, 7);
  std::vector<double> times_us;
  size_t k = 0, successes = 0;
  for (auto _ : state) {
    const size_t i = k++ % targets.size();
    const auto start = std::chrono::steady_clock::now();
    const IkResult result = ik.Solve(targets[i].base_T_tcp, i);
    const auto stop = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(result.q.data());
    successes += result.success;
    times_us.push_back(std::chrono::duration<double, std::micro>(stop - start).count());
  }
  std::sort(times_us.begin(), times_us.end());
  state.counters["median_us"] = times_us[times_us.size() / 2];
  state.counters["p90_us"] = times_us[times_us.size() * 9 / 10];
  state.counters["max_us"] = times_us.back();
  state.counters["success"] = static_cast<double>(successes) / static_cast<double>(k);
}
// Enough iterations to cover the whole set at least once.
BENCHMARK(BM_IK)->Iterations(2000)->Unit(benchmark::kMicrosecond);

// The cost of a failure: a target 2 m away runs every restart.
void BM_IKUnreachable(benchmark::State& state) {
  const InverseKinematics ik(PandaChain());
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() << 2.0, 0.0, 0.3;
  for (auto _ : state) {
    benchmark::DoNotOptimize(ik.Solve(far, 1).q.data());
  }
}
BENCHMARK(BM_IKUnreachable)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace tts::robots

BENCHMARK_MAIN();
