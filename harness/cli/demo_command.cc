#include "harness/cli/demo_command.h"

#include <cstdio>
#include <iostream>
#include <memory>

#include "common/config/data_path.h"
#include "harness/cli/cli_support.h"
#include "harness/cli/output_path.h"
#include "harness/cli/render_command.h"
#include "harness/demo/pick_demo.h"
#include "harness/rig/sim_rig.h"

namespace tts::cli {
namespace {

struct DemoArgs {
  std::string scene = "scenarios/scenes/default.yaml";
  std::string object = "red_cube";
  std::string out = "out/demo";
};

}  // namespace

void AddDemoCommand(CLI::App& app) {
  auto args = std::make_shared<DemoArgs>();
  CLI::App* cmd =
      app.add_subcommand("demo", "Render the scene, pick up an object by physics, render again; prints what happened");
  cmd->add_option("--scene", args->scene, "scene YAML")->capture_default_str();
  cmd->add_option("--object", args->object, "the object to pick")->capture_default_str();
  cmd->add_option("--out", args->out, "output directory for the images")->capture_default_str();
  cmd->callback([args] {
    const std::string scene_path = config::ResolveInputPath(args->scene);
    RequireFile(scene_path, "--scene");
    rig::SimRig rig(world::LoadSceneConfig(scene_path));
    int object = -1;
    try {
      object = rig.world().ObjectIndex(args->object);
    } catch (const std::out_of_range& e) {
      throw UsageError(std::string("--object: ") + e.what());
    }
    RequireOutputDirectory(args->out, "--out", {{scene_path, "--scene"}});
    MakeDirectories(args->out);
    std::vector<std::string> files = WriteViews(rig.cameras().Capture(), args->out, "before_");
    std::cout << "scene " << args->scene << ": " << rig.world().num_objects() << " objects, picking '" << args->object
              << "'\n";
    const demo::PickReport report = demo::RunPick(&rig.world(), &rig.backend(), object);
    for (const demo::PickPhase& p : report.phases)
      std::printf("  t=%6.2f s  %-9s %s\n", p.end_time_s, p.name.c_str(), p.detail.c_str());
    const std::vector<std::string> after = WriteViews(rig.cameras().Capture(), args->out, "after_");
    files.insert(files.end(), after.begin(), after.end());
    std::printf("result: %s (grasp %s, lifted %.1f mm, slip in the hand %.2f mm)\n",
                report.grasp_detected && report.lifted ? "picked up" : "FAILED",
                report.grasp_detected ? "detected" : "not detected", report.object_lift_m * 1000, report.slip_m * 1000);
    std::cout << "images (both views, before and after):\n";
    for (const std::string& f : files)
      if (f.find("_rgb.png") != std::string::npos) std::cout << "  " << f << "\n";
    std::cout << "  (depth, 16-bit depth and segmentation beside them in " << args->out << ")\n";
    if (!(report.grasp_detected && report.lifted)) throw std::runtime_error("the pick failed");
  });
}

}  // namespace tts::cli
