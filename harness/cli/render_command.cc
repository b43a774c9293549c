#include "harness/cli/render_command.h"

#include <fstream>
#include <iostream>
#include <memory>

#include "harness/cli/cli_support.h"
#include "harness/rig/sim_rig.h"
#include "harness/sensors/image_views.h"
#include "harness/sensors/png_io.h"

namespace tts::cli {
namespace {

struct RenderArgs {
  std::string scene;
  std::string out;
  int width = 0;
  int height = 0;
  double settle_s = 0.0;
};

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
  CLI::App* cmd = app.add_subcommand(
      "render", "Render a scene from both cameras into PNGs (rgb, depth, 16-bit depth in mm, segmentation)");
  cmd->add_option("--scene", args->scene, "scene YAML (e.g. scenarios/scenes/default.yaml)")->required();
  cmd->add_option("--out", args->out, "output directory")->required();
  cmd->add_option("--width", args->width, "image width in px (default: the scene's)")->check(CLI::Range(8, 4096));
  cmd->add_option("--height", args->height, "image height in px (default: the scene's)")->check(CLI::Range(8, 4096));
  cmd->add_option("--settle", args->settle_s, "simulate this long (s) before rendering")->check(CLI::Range(0.0, 60.0));
  cmd->callback([args] {
    RequireFile(args->scene, "--scene");
    rig::SimRig rig(world::LoadSceneConfig(args->scene), args->width, args->height);
    while (rig.world().time_s() < args->settle_s) rig.world().Step();
    MakeDirectories(args->out);
    std::vector<std::string> files = WriteViews(rig.cameras().Capture(), args->out);
    files.push_back(WriteEntities(rig.world(), args->out));
    std::cout << "rendered " << rig.cameras().cameras().size() << " views of " << args->scene << " at "
              << rig.cameras().cameras()[0].K.width << "x" << rig.cameras().cameras()[0].K.height << ":\n";
    for (const std::string& f : files) std::cout << "  " << f << "\n";
  });
}

}  // namespace tts::cli
