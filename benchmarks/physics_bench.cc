// Physics step of the Panda and 20 free objects on the table with the grasp-stable solver
// settings of harness/world/physics.yaml, the arm servoing (moving back and forth).
// Real-time factor = simulated time / wall time = items_per_second × time_step.

#include <benchmark/benchmark.h>

#include "common/config/data_path.h"
#include "harness/rig/sim_rig.h"

namespace tts {
namespace {

world::SceneConfig SceneWithObjects(int count) {
  world::SceneConfig scene = world::LoadSceneConfig(config::ResolveDataPath("scenarios/scenes/default.yaml"));
  scene.objects.clear();
  for (int i = 0; i < count; ++i) {
    world::ObjectSpec o;
    o.name = "object_" + std::to_string(i);
    const int kind = i % 3;
    o.geometry.type = kind == 0   ? robots::Geometry::Type::kBox
                      : kind == 1 ? robots::Geometry::Type::kCylinder
                                  : robots::Geometry::Type::kSphere;
    o.geometry.box_size_m.setConstant(0.04);
    o.geometry.radius_m = 0.02;
    o.geometry.length_m = 0.05;
    o.pose.translation() << 0.35 + 0.1 * (i % 5), -0.2 + 0.1 * (i / 5), 0.03;
    scene.objects.push_back(o);
  }
  return scene;
}

// range(0): free objects; range(1): 1 lets resting objects sleep (the default config), 0 keeps
// every object awake (the worst case: everything being pushed around).
void BM_PhysicsStep(benchmark::State& state) {
  world::SceneConfig scene = SceneWithObjects(static_cast<int>(state.range(0)));
  scene.world.physics.allow_sleeping = state.range(1) != 0;
  rig::SimRig rig(scene, 16, 16);
  world::World& world = rig.world();
  for (int i = 0; i < 240; ++i) world.Step();  // let everything settle
  robots::Vector7d q = robots::Vector7d(Eigen::VectorXd(robots::PandaReadyPose()));
  int64_t steps = 0;
  for (auto _ : state) {
    if (steps % 480 == 0) {  // a new arm target every 2 s of simulated time
      q[0] = q[0] > 0 ? -0.4 : 0.4;
      rig.backend().CommandJoints(q);
    }
    world.Step();
    ++steps;
  }
  state.SetItemsProcessed(steps);
  state.counters["realtime_factor"] =
      benchmark::Counter(static_cast<double>(steps) * world.config().physics.time_step_s, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PhysicsStep)
    ->Args({0, 1})
    ->Args({20, 1})
    ->Args({20, 0})
    ->ArgNames({"objects", "sleep"})
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace tts

BENCHMARK_MAIN();
