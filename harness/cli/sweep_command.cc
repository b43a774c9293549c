#include "harness/cli/sweep_command.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <thread>

#include "harness/cli/cli_support.h"
#include "harness/cli/cli_validators.h"
#include "harness/cli/output_path.h"
#include "harness/eval/slurm_submit.h"
#include "harness/eval/sweep_compare.h"
#include "harness/eval/sweep_runner.h"
#include "harness/eval/sweep_spec.h"

namespace tts::cli {
namespace {

struct SweepArgs {
  std::string file;
  std::string out;
  int jobs = 1;
  int shard = -1;
  bool slurm = false;
  bool wait = false;
  std::string tonight, baseline, report;
  double alpha = 0.05;
  double speed_tolerance = 0.25;
};

eval::SweepSpec Load(const std::string& file) {
  RequireFile(file, "FILE");
  eval::SweepSpec spec = eval::LoadSweepSpec(file);
  eval::PlanSweep(spec);  // every controller config and setting checked before anything runs
  return spec;
}

void WriteFile(const std::string& path, const std::string& text) {
  std::ofstream f(path);
  f << text;
  if (!f) throw std::runtime_error(path + ": cannot write");
}

void AddPlan(CLI::App* sweep) {
  auto a = std::make_shared<SweepArgs>();
  CLI::App* cmd = sweep->add_subcommand("plan", "Check a sweep file and print its cells, episodes and shards");
  cmd->add_option("file", a->file, "sweep file (YAML)")->required();
  cmd->callback([a] {
    const eval::SweepSpec spec = Load(a->file);
    const nlohmann::ordered_json plan = eval::PlanSweep(spec);
    std::printf(
        "sweep %s (%s, hash %s): %d controllers x %d settings = %d cells, %d episodes each, %d episodes in "
        "%d shards\n",
        spec.name.c_str(), spec.source.c_str(), plan["hash"].get<std::string>().c_str(),
        static_cast<int>(spec.controllers.size()), static_cast<int>(spec.settings.size()), spec.CellCount(),
        spec.episodes, spec.EpisodeCount(), spec.shards);
    for (const eval::SweepController& c : spec.controllers) {
      std::printf("  %s: controller %s", c.label.c_str(), c.controller.c_str());
      if (!c.config.empty()) std::printf(", config %s", c.config.c_str());
      for (const std::string& o : c.overrides) std::printf(", --set %s", o.c_str());
      std::printf("\n");
      for (const std::string& s : spec.settings)
        std::printf("    %s x %d (episodes %d..%d)\n", s.c_str(), spec.episodes, spec.first_episode,
                    spec.first_episode + spec.episodes - 1);
    }
    std::printf("  episodes per shard:");
    for (const auto& n : plan["episodes_per_shard"]) std::printf(" %d", n.get<int>());
    std::printf("\n");
  });
}

void AddRun(CLI::App* sweep) {
  auto a = std::make_shared<SweepArgs>();
  CLI::App* cmd =
      sweep->add_subcommand("run", "Run every shard of a sweep on local workers, then merge; rerun to resume");
  cmd->add_option("file", a->file, "sweep file (YAML)")->required();
  cmd->add_option("--out", a->out, "output folder")->required();
  cmd->add_option("--jobs", a->jobs, "worker processes")->check(CLI::Range(1, 256))->capture_default_str();
  cmd->add_flag("--slurm", a->slurm,
                "submit an sbatch array (one task per unfinished shard) and a dependent merge job instead");
  cmd->add_flag("--wait", a->wait, "with --slurm: wait until the merge job has finished");
  cmd->callback([a] {
    const eval::SweepSpec spec = Load(a->file);
    RequireOutputDirectory(a->out, "--out", {{a->file, "the sweep file"}});
    MakeDirectories(a->out);
    if (a->slurm) {
      const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
      const eval::SlurmSubmission s = eval::SubmitSweepToSlurm(spec, a->out, self);
      std::string shards;
      for (int i : s.shards) shards += (shards.empty() ? "" : ",") + std::to_string(i);
      if (s.shards.empty())
        std::printf("every shard is finished; merge job %s\n", s.merge_job.c_str());
      else
        std::printf("array job %s (shards %s), merge job %s; logs in %s/slurm/\n", s.array_job.c_str(), shards.c_str(),
                    s.merge_job.c_str(), a->out.c_str());
      std::fflush(stdout);
      if (!a->wait) return;
      while (eval::SlurmJobPending(s.merge_job)) std::this_thread::sleep_for(std::chrono::seconds(1));
      const std::string merged_path = a->out + "/merged.json";
      std::ifstream f(merged_path);
      if (!f)
        throw std::runtime_error("the merge job " + s.merge_job + " left no " + merged_path + " (see " + a->out +
                                 "/slurm/merge.log)");
      const nlohmann::ordered_json merged = nlohmann::ordered_json::parse(f);
      std::printf("%d episodes, %d missing, %d errors; report in %s/sweep.md\n", spec.EpisodeCount(),
                  merged["missing_episodes"].get<int>(), merged["error_episodes"].get<int>(), a->out.c_str());
      return;
    }
    int crashed = 0;
    for (int i = 0; i < spec.shards; ++i) crashed += eval::RunShard(spec, i, a->out, a->jobs);
    const nlohmann::ordered_json merged = eval::MergeSweep(spec, a->out);
    std::printf("%d episodes, %d missing, %d errors (%d crashed workers); report in %s/sweep.md\n", spec.EpisodeCount(),
                merged["missing_episodes"].get<int>(), merged["error_episodes"].get<int>(), crashed, a->out.c_str());
  });
}

void AddShard(CLI::App* sweep) {
  auto a = std::make_shared<SweepArgs>();
  CLI::App* cmd =
      sweep->add_subcommand("shard", "Run one shard of a sweep (what a Slurm array task runs); rerun to resume");
  cmd->add_option("file", a->file, "sweep file (YAML)")->required();
  cmd->add_option("--out", a->out, "output folder")->required();
  cmd->add_option("--index", a->shard, "shard, 0-based")->required()->check(CLI::NonNegativeNumber);
  cmd->add_option("--jobs", a->jobs, "worker processes")->check(CLI::Range(1, 256))->capture_default_str();
  cmd->callback([a] {
    const eval::SweepSpec spec = Load(a->file);
    if (a->shard >= spec.shards)
      throw UsageError("--index " + std::to_string(a->shard) + ": the sweep has shards 0.." +
                       std::to_string(spec.shards - 1));
    RequireOutputDirectory(a->out, "--out", {{a->file, "the sweep file"}});
    MakeDirectories(a->out);
    const int crashed = eval::RunShard(spec, a->shard, a->out, a->jobs);
    std::printf("shard %d of %d done (%d crashed workers) in %s\n", a->shard, spec.shards, crashed,
                eval::ShardDir(a->out, a->shard).c_str());
  });
}

void AddMerge(CLI::App* sweep) {
  auto a = std::make_shared<SweepArgs>();
  CLI::App* cmd = sweep->add_subcommand("merge", "Merge the shards of a sweep into merged.json, sweep.md, sweep.csv");
  cmd->add_option("file", a->file, "sweep file (YAML)")->required();
  cmd->add_option("--out", a->out, "output folder of the sweep")->required()->check(CLI::ExistingDirectory);
  cmd->callback([a] {
    const eval::SweepSpec spec = Load(a->file);
    const nlohmann::ordered_json merged = eval::MergeSweep(spec, a->out);
    std::printf("%d episodes, %d missing, %d errors; report in %s/sweep.md\n", spec.EpisodeCount(),
                merged["missing_episodes"].get<int>(), merged["error_episodes"].get<int>(), a->out.c_str());
  });
}

void AddCompare(CLI::App* sweep) {
  auto a = std::make_shared<SweepArgs>();
  CLI::App* cmd = sweep->add_subcommand(
      "compare",
      "Compare a merged sweep with a baseline: flags significant success drops and speed regressions. Exit 0: none, "
      "3: a regression, 4: no regression but tonight is incomplete, 2: bad input");
  cmd->add_option("tonight", a->tonight, "merged sweep folder (of tts sweep run/merge)")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("baseline", a->baseline, "merged sweep folder to compare against")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--alpha", a->alpha, "family-wise significance level across cells")
      ->check(FiniteRange(1e-6, 0.5))
      ->capture_default_str();
  cmd->add_option("--speed-tolerance", a->speed_tolerance, "flag a cell this much slower (0.25 = 25%)")
      ->check(FiniteRange(0.0, 100.0))
      ->capture_default_str();
  cmd->add_option("--report", a->report, "write REPORT.md, REPORT.csv and REPORT.json (default TONIGHT/compare)");
  cmd->callback([a] {
    eval::CompareOptions o;
    o.alpha = a->alpha;
    o.speed_tolerance = a->speed_tolerance;
    eval::Comparison c;
    try {
      c = eval::CompareSweepDirs(a->tonight, a->baseline, o);
    } catch (const std::runtime_error& e) {
      throw UsageError(e.what());
    }
    const std::string prefix = a->report.empty() ? a->tonight + "/compare" : a->report;
    WriteFile(prefix + ".md", c.markdown);
    WriteFile(prefix + ".csv", c.csv);
    WriteFile(prefix + ".json", c.json.dump(2) + "\n");
    std::cout << c.markdown;
    std::cout.flush();
    if (c.exit_code != eval::kCompareOk) throw ExitStatus{c.exit_code};
  });
}

}  // namespace

void AddSweepCommand(CLI::App& app) {
  CLI::App* sweep = app.add_subcommand("sweep", "Sweep files: plan, run (local), shard, merge, compare");
  sweep->require_subcommand(1);
  AddPlan(sweep);
  AddRun(sweep);
  AddShard(sweep);
  AddMerge(sweep);
  AddCompare(sweep);
}

}  // namespace tts::cli
