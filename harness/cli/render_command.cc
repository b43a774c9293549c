#include "harness/cli/render_command.h"

#include <fstream>
#include <iostream>
#include <memory>

#include "common/config/data_path.h"
#include "harness/cli/cli_support.h"
#include "harness/cli/cli_validators.h"
#include "harness/cli/output_path.h"
#include "harness/eval/sweep.h"
#include "harness/rig/framing.h"
#include "harness/rig/sim_rig.h"
#include "harness/sensors/image_views.h"
#include "harness/sensors/png_io.h"
#include "scenarios/task.h"

namespace tts::cli {
namespace {

struct RenderArgs {
  std::string scene;
  std::string scenario;
  uint64_t seed = 0;
  bool seed_given = false;
  std::string out;
  int width = 0;
  int height = 0;
  double settle_s = 0.0;
  int measure = 0;
};

// The framing table of rig::MeasureFraming, as Markdown.
void PrintFraming(const scenarios::ScenarioSpec& spec, const rig::FramingOptions& options) {
  std::cout << "| view | object | instances | visible | at the edge | min margin (px) | min across (px) | median "
               "across (px) | min pixels |\n|:---|:---|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const rig::FramingRow& r : rig::MeasureFraming(spec, options))
    std::cout << "| " << r.view << " | " << r.kind << " | " << r.instances << " | " << r.visible << " | " << r.at_border
              << " | " << r.min_margin_px << " | " << r.min_across_px << " | " << r.median_across_px << " | "
              << r.min_pixels << " |\n";
}

// <dir>/entities.json: segmentation id -> what it is.
std::string WriteEntities(const world::World& world, const std::string& dir) {
  const std::string path = dir + "/entities.json";
  std::ofstream f(path);
  f << "[\n";
  const auto& entities = world.entities();
  for (size_t i = 0; i < entities.size(); ++i) {
    const world::Entity& e = entities[i];
    const char* kind = e.kind == world::EntityKind::kTable       ? "table"
                       : e.kind == world::EntityKind::kRobotLink ? "robot_link"
                       : e.kind == world::EntityKind::kObject    ? "object"
                                                                 : "object_part";
    f << "  {\"id\": " << e.id << ", \"name\": \"" << e.name << "\", \"kind\": \"" << kind << "\"}"
      << (i + 1 < entities.size() ? "," : "") << "\n";
  }
  f << "]\n";
  if (!f) throw std::runtime_error(path + ": cannot write");
  return path;
}

}  // namespace

std::vector<std::string> WriteViews(const std::vector<robots::CameraFrame>& frames, const std::string& dir,
                                    const std::string& prefix) {
  std::vector<std::string> paths;
  for (const robots::CameraFrame& f : frames) {
    const std::string base = dir + "/" + prefix + f.name;
    sensors::WritePng(base + "_rgb.png", f.rgb);
    sensors::WritePng(base + "_depth.png", sensors::DepthColormap(f.depth_m));
    sensors::WriteDepthPng16(base + "_depth_mm.png", f.depth_m);
    paths.insert(paths.end(), {base + "_rgb.png", base + "_depth.png", base + "_depth_mm.png"});
    if (!f.segmentation.empty()) {
      sensors::WritePng(base + "_seg.png", sensors::SegmentationColors(f.segmentation));
      paths.push_back(base + "_seg.png");
    }
  }
  return paths;
}

void AddRenderCommand(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand("render",
                                     "Render a scene, or the first frame of a scenario's episode, from every camera "
                                     "into PNGs (rgb, depth, 16-bit depth in mm, segmentation)");
  CLI::Option* scene = cmd->add_option("--scene", args->scene, "scene YAML (e.g. scenarios/scenes/default.yaml)");
  CLI::Option* scenario =
      cmd->add_option("--scenario", args->scenario, "a setting name (e.g. dsb_seen) or a scenario file: its episode");
  scene->excludes(scenario);
  cmd->add_option("--seed", args->seed, "the episode's seed (with --scenario; default: its first episode's)")
      ->check(SeedNumber())
      ->needs(scenario)
      ->each([args](const std::string&) { args->seed_given = true; });
  cmd->add_option("--out", args->out, "output directory (required unless --measure)");
  cmd->add_option("--width", args->width, "image width in px (default: the scene's)")->check(CLI::Range(8, 4096));
  cmd->add_option("--height", args->height, "image height in px (default: the scene's)")->check(CLI::Range(8, 4096));
  cmd->add_option("--settle", args->settle_s, "simulate this long (s) before rendering")->check(FiniteRange(0.0, 60.0));
  cmd->add_option("--measure", args->measure,
                  "with --scenario: instead of writing images, print how many px across every kind of object is "
                  "in each view over the scenario's first N episodes (docs/cameras.md)")
      ->needs(scenario)
      ->check(CLI::Range(1, 1000));
  cmd->callback([args] {
    if (args->scene.empty() == args->scenario.empty()) throw UsageError("render: give --scene or --scenario");
    if (args->out.empty() && args->measure == 0) throw UsageError("render: --out is required (unless --measure)");
    std::unique_ptr<scenarios::Task> task;
    std::string what = args->scene;
    if (!args->scenario.empty()) {
      const std::string path = eval::ScenarioPath(args->scenario);
      RequireFile(path, "--scenario");
      const scenarios::ScenarioSpec spec = scenarios::LoadScenario(path);
      if (args->measure > 0) {
        PrintFraming(spec, {args->measure, args->width, args->height, args->settle_s > 0 ? args->settle_s : 0.5, true});
        return;
      }
      const uint64_t seed = args->seed_given ? args->seed : spec.EpisodeSeed(0);
      task = std::make_unique<scenarios::Task>(spec, seed);
      what = spec.name + " seed " + std::to_string(seed);
    } else {
      args->scene = config::ResolveInputPath(args->scene);
      RequireFile(args->scene, "--scene");
    }
    RequireOutputDirectory(args->out, "--out", {{args->scene, "--scene"}});
    rig::SimRig rig(task ? task->scene() : world::LoadSceneConfig(args->scene), args->width, args->height);
    if (task) task->Build(&rig.world());
    while (rig.world().time_s() < args->settle_s) rig.world().Step();
    MakeDirectories(args->out);
    std::vector<std::string> files = WriteViews(rig.cameras().Capture(), args->out);
    files.push_back(WriteEntities(rig.world(), args->out));
    std::cout << "rendered " << rig.cameras().cameras().size() << " views of " << what << " at "
              << rig.cameras().cameras()[0].width << "x" << rig.cameras().cameras()[0].height << ":\n";
    for (const std::string& f : files) std::cout << "  " << f << "\n";
  });
}

}  // namespace tts::cli
