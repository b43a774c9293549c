#include "harness/cli/dataset_command.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "harness/cli/cli_support.h"
#include "harness/cli/output_path.h"
#include "harness/inspect/dataset_info.h"
#include "harness/inspect/dataset_input.h"
#include "harness/inspect/demo_video.h"
#include "harness/inspect/graph_dot.h"
#include "harness/inspect/transition_graph.h"

namespace tts::cli {
namespace {

struct InfoArgs {
  std::string file;
  bool json = false;
  bool verify = false;
  int top = 10;
};

struct VideoArgs {
  std::string file;
  std::string demo;
  std::string out;
  int scale = 3;
  int trail = 10;
  std::string frames_dir;
  int every = 10;
};

struct GraphArgs {
  std::string file;
  std::string out;
  bool with_gripper = false;
};

// Bad input files are the user's (exit 2), with the reader's one-line message.
template <typename Fn>
void AsUsageErrors(Fn&& fn) {
  try {
    fn();
  } catch (const inspect::DatasetInputError& e) {
    throw UsageError(e.what());
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
}

// An output file's directory must exist: one clear line rather than a library's complaint.
void RequireOutputDir(const std::string& path, const std::string& flag) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty() && !std::filesystem::is_directory(parent, ec))
    throw UsageError(flag + ": directory '" + parent.string() + "' does not exist");
}

void AddInfo(CLI::App& parent) {
  auto a = std::make_shared<InfoArgs>();
  CLI::App* cmd = parent.add_subcommand(
      "info", "Summarise a dataset: demos, frames, lengths, transitions, attempts, tracker error");
  cmd->add_option("file", a->file, "dataset (.h5)")->required();
  cmd->add_flag("--json", a->json, "print JSON instead of text");
  cmd->add_flag("--verify", a->verify, "also read back every frame (finds damaged image chunks; slower)");
  cmd->add_option("--top", a->top, "transition types to list (-1: all)")->capture_default_str();
  cmd->callback([a] {
    AsUsageErrors([&] {
      const inspect::DatasetInfo info = inspect::ReadDatasetInfo(a->file, a->verify);
      if (a->json)
        std::cout << inspect::InfoJson(info) << "\n";
      else
        inspect::WriteInfoText(info, std::cout, a->top);
    });
  });
}

void AddVideo(CLI::App& parent) {
  auto a = std::make_shared<VideoArgs>();
  CLI::App* cmd = parent.add_subcommand(
      "video", "Write one demo as a video: both views, time, transition, relations, point tracks");
  cmd->add_option("file", a->file, "dataset (.h5)")->required();
  cmd->add_option("--demo", a->demo, "demo: K or demo_K")->required();
  cmd->add_option("--out", a->out, "output video (.mp4)")->required();
  cmd->add_option("--scale", a->scale, "pixel scale of each view (128 -> 384 at 3)")
      ->check(CLI::Range(1, 16))
      ->capture_default_str();
  cmd->add_option("--trail", a->trail, "tracker trail length, frames")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_option("--frames-dir", a->frames_dir, "also write every --every-th frame here as PNG");
  cmd->add_option("--every", a->every, "PNG every N frames (with --frames-dir)")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->callback([a] {
    RequireOutputFile(a->out, "--out", {{a->file, "the dataset argument"}});
    RequireOutputDir(a->out, "--out");
    inspect::VideoOptions o;
    o.scale = a->scale;
    o.trail_frames = a->trail;
    o.frames_dir = a->frames_dir;
    o.frames_every = a->every;
    inspect::VideoSummary s;
    AsUsageErrors([&] { s = inspect::WriteDemoVideo(a->file, a->demo, a->out, o); });
    std::printf("%s: %s, %d frames at %.2f fps%s, %dx%d -> %s\n", a->file.c_str(), s.demo.c_str(), s.frames, s.fps,
                s.fps_known ? "" : " (record_every unknown: 15 fps assumed)", s.width, s.height, a->out.c_str());
    if (s.pngs > 0) std::printf("%d PNG frames in %s\n", s.pngs, a->frames_dir.c_str());
  });
}

void AddGraph(CLI::App& parent) {
  auto a = std::make_shared<GraphArgs>();
  CLI::App* cmd = parent.add_subcommand("graph", "Write the triplet-transition graph of the demos as Graphviz DOT");
  cmd->add_option("file", a->file, "dataset (.h5)")->required();
  cmd->add_option("--out", a->out, "output graph (.dot)")->required();
  cmd->add_flag("--with-gripper", a->with_gripper, "keep the gripper's own transitions (over, grasped, not_grasped)");
  cmd->callback([a] {
    RequireOutputFile(a->out, "--out", {{a->file, "the dataset argument"}});
    RequireOutputDir(a->out, "--out");
    inspect::TransitionGraph graph;
    inspect::GraphFilter filter;
    filter.drop_gripper = !a->with_gripper;
    AsUsageErrors([&] { graph = inspect::LoadTransitionGraph(a->file, filter); });
    const int demos = graph.paths() + graph.empty_paths();
    inspect::DotOptions o;
    o.title = std::filesystem::path(a->file).filename().string() + ": " + std::to_string(demos) + " demos";
    std::ofstream out(a->out);
    inspect::WriteDot(graph, out, o);
    out.close();
    if (!out) throw std::runtime_error(a->out + ": cannot write the graph");
    std::printf("%s: %d demos, %d paths -> %zu triplets, %zu edges, %zu start nodes, %zu branch nodes -> %s\n",
                a->file.c_str(), demos, graph.paths(), graph.nodes().size(), graph.edges().size(),
                graph.StartNodes().size(), graph.BranchNodes().size(), a->out.c_str());
  });
}

}  // namespace

void AddDatasetCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("dataset", "Look at a recorded dataset: info, video, graph");
  cmd->require_subcommand(1);
  AddInfo(*cmd);
  AddVideo(*cmd);
  AddGraph(*cmd);
}

}  // namespace tts::cli
