// Off-screen rendering throughput: a table with 29 objects on it, one view, RGB + depth +
// segmentation read back. Targets on one core (LP_NUM_THREADS=1): >= 500 frames/s at
// 128x128, >= 100 frames/s at 1280x720.

#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "common/vision/camera_model.h"
#include "harness/render/renderer.h"

namespace tts::render {
namespace {

using robots::Geometry;

std::vector<RenderShape> TableScene() {
  std::vector<RenderShape> shapes;
  RenderShape table;
  table.geometry.type = Geometry::Type::kBox;
  table.geometry.box_size_m = {1.2, 0.8, 0.05};
  table.world_T_shape.translation() = Eigen::Vector3d(0.5, 0.0, -0.025);
  table.rgba = {0.6, 0.45, 0.3, 1.0};
  table.id = 1;
  shapes.push_back(table);
  // 29 objects on a 6 x 5 grid (one cell left free), cycling box, cylinder, sphere.
  for (int i = 0; i < 29; ++i) {
    RenderShape s;
    const int kind = i % 3;
    const double size = 0.03 + 0.01 * (i % 4);
    s.geometry.type = kind == 0   ? Geometry::Type::kBox
                      : kind == 1 ? Geometry::Type::kCylinder
                                  : Geometry::Type::kSphere;
    s.geometry.box_size_m = {size, size * 1.3, size};
    s.geometry.radius_m = size / 2;
    s.geometry.length_m = size * 1.5;
    const double height = kind == 0 ? size : kind == 1 ? size * 1.5 : size;
    s.world_T_shape = Eigen::Translation3d(0.05 + 0.17 * (i % 6), -0.3 + 0.15 * (i / 6), height / 2) *
                      Eigen::AngleAxisd(0.3 * i, Eigen::Vector3d::UnitZ());
    s.rgba = {0.2 + 0.15 * (i % 5), 0.3 + 0.1 * (i % 7), 0.9 - 0.1 * (i % 6), 1.0};
    s.id = static_cast<uint16_t>(2 + i);
    shapes.push_back(s);
  }
  return shapes;
}

Camera ThirdPersonCamera(int width, int height) {
  Camera camera;
  camera.K.width = width;
  camera.K.height = height;
  // 60 degree horizontal field of view, square pixels, centred principal point.
  camera.K.fx = camera.K.fy = width / (2.0 * std::tan(M_PI / 6));
  camera.K.cx = width / 2.0;
  camera.K.cy = height / 2.0;
  camera.world_T_cam = vision::LookAt({1.5, 0.0, 0.8}, {0.45, 0.0, 0.0});
  camera.near_m = 0.05;
  camera.far_m = 5.0;
  return camera;
}

void BM_RenderTableScene(benchmark::State& state) {
  const int width = static_cast<int>(state.range(0)), height = static_cast<int>(state.range(1));
  const bool with_segmentation = state.range(2) != 0;
  Renderer renderer(width, height);
  const Camera camera = ThirdPersonCamera(width, height);
  const std::vector<RenderShape> shapes = TableScene();
  robots::CameraFrame frame;
  renderer.RenderInto(camera, shapes, with_segmentation, frame);  // warm the mesh cache
  for (auto _ : state) {
    renderer.RenderInto(camera, shapes, with_segmentation, frame);
    benchmark::DoNotOptimize(frame.depth_m.data.data());
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderTableScene)
    ->ArgNames({"w", "h", "seg"})
    ->Args({128, 128, 1})
    ->Args({1280, 720, 1})
    ->Args({128, 128, 0})
    ->Args({1280, 720, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Render() returning a fresh frame (allocates the images every call).
void BM_RenderTableSceneAllocating(benchmark::State& state) {
  const int width = static_cast<int>(state.range(0)), height = static_cast<int>(state.range(1));
  Renderer renderer(width, height);
  const Camera camera = ThirdPersonCamera(width, height);
  const std::vector<RenderShape> shapes = TableScene();
  renderer.Render(camera, shapes, true);
  for (auto _ : state) {
    robots::CameraFrame frame = renderer.Render(camera, shapes, true);
    benchmark::DoNotOptimize(frame.depth_m.data.data());
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderTableSceneAllocating)
    ->ArgNames({"w", "h"})
    ->Args({128, 128})
    ->Args({1280, 720})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace tts::render

BENCHMARK_MAIN();
