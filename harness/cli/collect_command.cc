#include "harness/cli/collect_command.h"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

#include "harness/cli/cli_support.h"
#include "harness/cli/cli_validators.h"
#include "harness/cli/output_path.h"
#include "harness/collect/collection.h"
#include "harness/eval/sweep.h"

namespace tts::cli {
namespace {

struct CollectArgs {
  std::string scenario;
  std::string embodiment = "robot";
  int episodes = 0;
  int annotated = 5;
  int jobs = 1;
  std::string out;
  int size = 128;
  int record_every = 1;
  double action_noise_m = 0;
  double scale_trial = 0;
};

}  // namespace

void AddCollectCommand(CLI::App& app) {
  auto a = std::make_shared<CollectArgs>();
  CLI::App* cmd = app.add_subcommand(
      "collect",
      "Collect demonstrations (expert robot demos or human-hand videos) into an HDF5 dataset; rerun to resume");
  cmd->add_option("--scenario", a->scenario, "setting name (scenarios/settings/NAME.yaml) or file")
      ->required()
      ->check(NotAFlag());
  cmd->add_option("--embodiment", a->embodiment,
                  "robot (expert demos, seen settings only) or human (action-free videos)")
      ->check(CLI::IsMember({"robot", "human"}))
      ->capture_default_str();
  cmd->add_option("--episodes", a->episodes, "demos to store (default: 30 robot, 50 human)")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--annotated", a->annotated, "the first this many demos are marked annotated")
      ->check(CLI::Range(0, 100000))
      ->capture_default_str();
  cmd->add_option("--jobs", a->jobs, "worker processes at once")->check(CLI::Range(1, 256))->capture_default_str();
  cmd->add_option("--out", a->out, "dataset file (.h5)")->required()->check(NotAFlag());
  cmd->add_option("--size", a->size, "stored image size in px (both views, square)")
      ->check(CLI::Range(16, 1280))
      ->capture_default_str();
  cmd->add_option("--action-noise", a->action_noise_m,
                  "robot demos: TCP target noise in m (DART; the clean targets are recorded), e.g. 0.01")
      ->check(FiniteRange(0.0, 0.05))
      ->capture_default_str();
  cmd->add_option("--scale-trial", a->scale_trial,
                  "balancing: the share of demos (robot or human) that put every weight in first, then take the "
                  "unneeded ones out (ExpertOptions::scale_trial_probability)")
      ->check(FiniteRange(0.0, 1.0))
      ->capture_default_str();
  cmd->add_option("--record-every", a->record_every, "record every k-th control step (15 Hz)")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  cmd->callback([a] {
    const std::string path = eval::ScenarioPath(a->scenario);
    RequireFile(path, "--scenario");
    RequireOutputFile(a->out, "--out", {{path, "--scenario"}});
    collect::CollectOptions o;
    o.scenario = path;
    o.embodiment = dataset::EmbodimentFromString(a->embodiment);
    o.episodes = a->episodes;
    o.annotated = a->annotated;
    o.jobs = a->jobs;
    o.out = a->out;
    o.image_width = o.image_height = a->size;
    o.record_every = a->record_every;
    o.action_noise_m = a->action_noise_m;
    o.scale_trial_probability = a->scale_trial;
    collect::CollectSummary s;
    try {
      s = collect::RunCollection(o);
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
    const int wanted = a->episodes > 0 ? a->episodes : collect::DefaultEpisodes(o.embodiment);
    std::error_code ec;
    const double mb = static_cast<double>(std::filesystem::file_size(a->out, ec)) / 1e6;
    if (s.stored_before >= wanted) {
      std::printf("%s: already holds %d demos (asked for %d); nothing to do\n", a->out.c_str(), s.stored_before,
                  wanted);
      return;
    }
    std::printf("%s: %d %s demos (%d new), %d attempts, %d failed; %.1f MB\n", a->out.c_str(), s.stored,
                a->embodiment.c_str(), s.stored - s.stored_before, s.attempts, s.failed, mb);
    if (s.wall_time_s > 0)
      std::printf("collected %.0f s of episodes in %.0f s wall with %d jobs: %.1fx real time\n", s.sim_time_s,
                  s.wall_time_s, a->jobs, s.sim_time_s / s.wall_time_s);
  });
}

}  // namespace tts::cli
