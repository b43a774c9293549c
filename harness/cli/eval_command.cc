#include "harness/cli/eval_command.h"

#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "common/config/data_path.h"
#include "common/relations/vocabulary.h"
#include "controllers/registry.h"
#include "harness/cli/cli_support.h"
#include "harness/cli/cli_validators.h"
#include "harness/cli/output_path.h"
#include "harness/episode/episode_runner.h"
#include "harness/episode/video_recorder.h"
#include "harness/eval/output_lock.h"
#include "harness/eval/sweep.h"
#include "metrics/config_mix.h"
#include "metrics/csv_writer.h"
#include "metrics/markdown_writer.h"
#include "metrics/result_record.h"
#include "metrics/stage_taxonomy.h"
#include "metrics/table1.h"
#include "metrics/table2.h"
#include "scenarios/scenario_spec.h"

namespace tts::cli {
namespace {

struct EvalArgs {
  std::vector<std::string> scenarios;
  std::string controller;
  std::string config;
  std::vector<std::string> overrides;
  int episodes = 20;
  int first_episode = 0;
  int jobs = 1;
  std::string out;
  bool no_traces = false;
  std::string shard;
};

struct ReportArgs {
  std::string dir;
  bool allow_mixed_configs = false;
};

struct RunArgs {
  std::string backend = "sim";
  std::string robot_ip;
  bool realtime = true;
  std::string safety;
  std::string instruction;
  std::string cameras;
  double duration_s = 0;
  std::string scenario;
  std::string controller;
  std::string config;
  std::vector<std::string> overrides;
  uint64_t seed = 0;
  std::string video;
  std::string trace;
};

// The --config path by the command-line rule (common/config/data_path.h), "" for none.
std::string ConfigPath(const std::string& config) { return config.empty() ? config : config::ResolveInputPath(config); }

controllers::ConfiguredController Controller(const std::string& name, const std::string& config,
                                             const std::vector<std::string>& overrides) {
  if (!config.empty()) RequireFile(config, "--config");
  try {
    return controllers::MakeConfiguredController(name, {config, overrides});
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
}

void AddSetOption(CLI::App* cmd, std::vector<std::string>* overrides) {
  cmd->add_option("--set", *overrides,
                  "override a controller setting, key.path=value (repeatable; unknown keys are refused)")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

void AddEval(CLI::App& app) {
  auto a = std::make_shared<EvalArgs>();
  CLI::App* cmd = app.add_subcommand(
      "eval", "Run a controller on scenarios in worker processes; one result file per episode; rerun to resume");
  cmd->add_option("--scenario", a->scenarios, "setting names (scenarios/settings/NAME.yaml) or files")
      ->required()
      ->expected(1, -1)
      ->check(NotAFlag());
  cmd->add_option("--controller", a->controller, "controller name")->required()->check(NotAFlag());
  cmd->add_option("--config", a->config, "controller YAML");
  AddSetOption(cmd, &a->overrides);
  cmd->add_option("--episodes", a->episodes, "episodes per scenario")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->add_option("--first-episode", a->first_episode,
                  "run episodes K .. K+episodes-1 (episode i uses the setting's seed base + i; Table I is 0..19, "
                  "episodes from 100 on are for development)")
      ->check(CLI::Range(0, 10000000))
      ->capture_default_str();
  cmd->add_option("--jobs", a->jobs, "worker processes")->check(CLI::Range(1, 256))->capture_default_str();
  cmd->add_option("--out", a->out, "results directory")->required()->check(NotAFlag());
  cmd->add_flag("--no-traces", a->no_traces, "do not write per-episode traces");
  cmd->add_option("--shard", a->shard, "run only shard i of N (i/N, 0-based): job k of the sweep is in shard k mod N");
  cmd->callback([a] {
    a->config = ConfigPath(a->config);
    int shard_index = 0, shard_count = 1;
    if (!a->shard.empty()) {
      char tail = 0;
      if (std::sscanf(a->shard.c_str(), "%d/%d%c", &shard_index, &shard_count, &tail) != 2 || shard_count < 1 ||
          shard_index < 0 || shard_index >= shard_count)
        throw UsageError("--shard '" + a->shard + "': expected i/N with 0 <= i < N, e.g. 0/4");
    }
    Controller(a->controller, a->config, a->overrides);  // fail fast on a bad name, config or override
    std::vector<NamedInput> inputs = {{a->config, "--config"}};
    for (const std::string& s : a->scenarios) {
      RequireFile(eval::ScenarioPath(s), "--scenario");
      inputs.push_back({eval::ScenarioPath(s), "--scenario"});
    }
    RequireOutputDirectory(a->out, "--out", inputs);
    eval::SweepOptions o;
    o.scenarios = a->scenarios;
    o.controller = a->controller;
    o.controller_config = a->config;
    o.controller_overrides = a->overrides;
    o.episodes = a->episodes;
    o.first_episode = a->first_episode;
    o.jobs = a->jobs;
    o.out_dir = a->out;
    o.write_traces = !a->no_traces;
    o.shard_index = shard_index;
    o.shard_count = shard_count;
    eval::SweepSummary s;
    try {
      s = eval::RunSweep(o);
    } catch (const eval::MixedResultsError& e) {
      throw UsageError(e.what());
    } catch (const eval::OutputBusyError& e) {
      throw UsageError(e.what());
    }
    std::printf(
        "%d episodes: %d already done, %d run now (%d succeeded, %d errors, %d crashed workers); results in %s\n",
        s.total, s.already_done, s.ran, s.succeeded, s.errors(), s.crashed, a->out.c_str());
    if (s.redone_unreadable + s.retried_errors > 0)
      std::printf("run again: %d unreadable result files, %d stored errors\n", s.redone_unreadable, s.retried_errors);
    // A nightly job must not call this green: any episode that ended in an error (its result
    // is written, marked "error") makes the exit status 1.
    if (s.errors() > 0) {
      std::fflush(stdout);
      for (const auto& [why, count] : s.error_reasons)
        std::fprintf(stderr, "tts eval: %d x error: %s\n", count, why.c_str());
      throw ExitStatus{1};
    }
  });
}

// Table II next to Table I: when DIR holds table2.json (written by `tts relation eval --out DIR`
// with the verifier's modes), DIR/table2.md and DIR/table2.csv are written from it.
void WriteTable2IfPresent(const std::string& dir) {
  const std::string path = dir + "/table2.json";
  std::ifstream in(path);
  if (!in) return;
  std::stringstream text;
  text << in.rdbuf();
  std::vector<std::string> header;
  const auto rows = metrics::Table2FromJson(text.str(), path, &header);
  std::ofstream md(dir + "/table2.md"), csv(dir + "/table2.csv");
  metrics::WriteTable2Markdown(rows, header, md, relations::Vocabulary());
  metrics::WriteTable2Csv(rows, csv);
  if (!md || !csv) throw std::runtime_error(dir + ": cannot write table2.md / table2.csv");
  std::cout << "\n";
  metrics::WriteTable2Markdown(rows, {}, std::cout, relations::Vocabulary());
}

// The failure taxonomy (metrics/stage_taxonomy.h) of the traces under DIR, when there are any:
// DIR/stages.md.
void WriteStagesIfTraced(const std::string& dir) {
  const metrics::StageTable stages = metrics::BuildStageTable(dir);
  if (stages.traces == 0) return;
  std::ofstream md(dir + "/stages.md");
  metrics::WriteStageTable(stages, md);
  if (!md) throw std::runtime_error(dir + ": cannot write stages.md");
  std::cout << "\nfailures by stage and per-subgoal success: " << dir << "/stages.md\n";
}

void AddReport(CLI::App& app) {
  auto a = std::make_shared<ReportArgs>();
  CLI::App* cmd = app.add_subcommand(
      "report", "Print the Table I layout of the results under DIR; writes DIR/table1.md and DIR/table1.csv");
  cmd->add_option("dir", a->dir, "results directory (of tts eval)")->required()->check(CLI::ExistingDirectory);
  cmd->add_flag("--allow-mixed-configs", a->allow_mixed_configs,
                "pool a cell's episodes even when their config hashes differ (warned)");
  cmd->callback([a] {
    std::vector<std::string> warnings;
    metrics::LoadStats stats;
    const std::vector<metrics::ResultRecord> records = metrics::LoadResultsDir(a->dir, &warnings, &stats);
    for (const std::string& w : warnings) std::cerr << "tts report: warning: " << w << "\n";
    const std::vector<std::string> mixed = metrics::MixedConfigCells(records);
    if (!mixed.empty() && !a->allow_mixed_configs) {
      for (const std::string& m : mixed) std::cerr << "tts report: " << m << "\n";
      throw UsageError(a->dir + ": " + std::to_string(mixed.size()) +
                       " table cell(s) pool episodes of different configs (listed above); rerun them into one "
                       "folder per config, or pass --allow-mixed-configs");
    }
    for (const std::string& m : mixed) std::cerr << "tts report: warning: mixed configs: " << m << "\n";
    metrics::Table1Inputs inputs;
    inputs.result_files_read = stats.files_found;
    inputs.notes = {"Simulated (tts-harness), not the paper's real-robot numbers.",
                    "Privileged controllers read the simulator's true state; they are a reference, not a contender."};
    const metrics::Table1 table = metrics::BuildTable1(records, inputs);
    metrics::MarkdownWriter markdown;
    metrics::CsvWriter csv;
    std::ofstream md_file(a->dir + "/table1.md"), csv_file(a->dir + "/table1.csv");
    markdown.Write(table, md_file);
    csv.Write(table, csv_file);
    if (!md_file || !csv_file) throw std::runtime_error(a->dir + ": cannot write table1.md / table1.csv");
    markdown.Write(table, std::cout);
    WriteStagesIfTraced(a->dir);
    WriteTable2IfPresent(a->dir);
  });
}

HardwareRunner& TheHardwareRunner() {
  static HardwareRunner runner;
  return runner;
}

// tts run --backend franka: the controller on a robot in real time, nothing from a simulator.
void RunOnHardware(const RunArgs& a) {
  if (!TheHardwareRunner())
    throw UsageError(
        "--backend franka: this tts was built without libfranka (scripts/install_libfranka.sh; "
        "docs/hardware.md)");
  if (a.robot_ip.empty()) throw UsageError("--backend franka needs --robot-ip");
  if (!a.video.empty() && a.cameras.empty())
    throw UsageError("--video with --backend franka records the real cameras: give --cameras FILE");
  if (!a.cameras.empty()) RequireFile(a.cameras, "--cameras");
  std::string instruction = a.instruction;
  double duration = a.duration_s;
  if (!a.scenario.empty()) {  // only its instruction and time limit: the scene is not simulated
    const std::string path = eval::ScenarioPath(a.scenario);
    RequireFile(path, "--scenario");
    const scenarios::ScenarioSpec spec = scenarios::LoadScenario(path);
    if (instruction.empty()) instruction = spec.instruction;
    if (duration <= 0) duration = spec.time_limit_s;
  }
  if (duration <= 0) duration = 60.0;
  controllers::ConfiguredController made = Controller(a.controller, a.config, a.overrides);
  const controllers::ControllerSpecs specs = made.controller->specs();
  if (specs.privileged)
    throw UsageError("--backend franka: controller '" + a.controller +
                     "' is privileged (it reads the simulator's ground truth), which a real robot does not have");
  if (specs.needs_segmentation)
    throw UsageError("--backend franka: controller '" + a.controller +
                     "' needs the renderer's instance masks (the perception stand-in); on a robot that is the "
                     "learned segmenter, not done yet (docs/hardware.md)");
  if (specs.needs_cameras && a.cameras.empty())
    throw UsageError("--backend franka: controller '" + a.controller +
                     "' needs cameras: give --cameras FILE (docs/hardware.md)");
  const std::vector<NamedInput> inputs = {{a.config, "--config"}, {a.cameras, "--cameras"}};
  if (!a.trace.empty()) RequireOutputFile(a.trace, "--trace", inputs);
  if (!a.video.empty()) RequireOutputFile(a.video, "--video", inputs);
  HardwareRunRequest request;
  request.robot_ip = a.robot_ip;
  request.realtime = a.realtime;
  request.safety = a.safety;
  request.instruction = instruction;
  request.duration_s = duration;
  request.seed = a.seed;
  request.trace = a.trace;
  request.cameras = a.cameras;
  request.video = a.video;
  request.controller = made.controller.get();
  TheHardwareRunner()(request);
}

void AddRun(CLI::App& app) {
  auto a = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand(
      "run",
      "Run one episode (simulated, or with --backend franka on a Franka or the FCI emulator in real time); "
      "optionally write a video of both views with the subgoal and time drawn on");
  cmd->add_option("--backend", a->backend, "sim (a simulated episode) or franka (libfranka, real time)")
      ->check(CLI::IsMember({"sim", "franka"}))
      ->capture_default_str();
  cmd->add_option("--robot-ip", a->robot_ip, "with --backend franka: the robot's (or emulator's) address");
  cmd->add_flag("!--no-realtime", a->realtime,
                "with --backend franka: let libfranka run without a real-time kernel (the emulator)");
  cmd->add_option("--safety", a->safety, "with --backend franka: safety limits YAML (default: panda_safety.yaml)");
  cmd->add_option("--instruction", a->instruction, "with --backend franka: the instruction (default: the scenario's)");
  cmd->add_option("--cameras", a->cameras,
                  "with --backend franka: camera file (the rig and a device, pipeline or video file per camera)");
  cmd->add_option("--duration", a->duration_s,
                  "with --backend franka: seconds to run (default: the scenario's "
                  "time limit, or 60)")
      ->check(FiniteRange(0.0, 1e6));
  cmd->add_option("--scenario", a->scenario, "setting name or file (with --backend franka: only its instruction)")
      ->check(NotAFlag());
  cmd->add_option("--controller", a->controller, "controller name")->required()->check(NotAFlag());
  cmd->add_option("--config", a->config, "controller YAML");
  AddSetOption(cmd, &a->overrides);
  cmd->add_option("--seed", a->seed, "episode seed")->check(SeedNumber())->capture_default_str();
  cmd->add_option("--video", a->video, "output video (.mp4)");
  cmd->add_option("--trace", a->trace, "output trace (.jsonl)");
  cmd->callback([a] {
    a->config = ConfigPath(a->config);
    if (a->backend == "franka") return RunOnHardware(*a);
    if (!a->robot_ip.empty() || !a->instruction.empty() || a->duration_s > 0 || !a->safety.empty() ||
        !a->cameras.empty())
      throw UsageError("--robot-ip, --instruction, --duration, --safety and --cameras go with --backend franka");
    if (a->scenario.empty()) throw UsageError("--scenario is required (with --backend sim)");
    const std::string path = eval::ScenarioPath(a->scenario);
    RequireFile(path, "--scenario");
    const std::vector<NamedInput> inputs = {{path, "--scenario"}, {a->config, "--config"}};
    if (!a->trace.empty()) RequireOutputFile(a->trace, "--trace", inputs);
    if (!a->video.empty()) RequireOutputFile(a->video, "--video", inputs);
    if (!a->trace.empty() && a->trace == a->video) throw UsageError("--trace and --video name the same file");
    const scenarios::ScenarioSpec spec = scenarios::LoadScenario(path);
    controllers::ConfiguredController made = Controller(a->controller, a->config, a->overrides);
    controllers::Controller* controller = made.controller.get();
    episode::RunOptions run;
    run.trace_path = a->trace;
    run.controller_config_path = a->config;
    run.controller_overrides = a->overrides;
    run.controller_settings = made.settings;
    std::unique_ptr<episode::VideoRecorder> video;
    if (!a->video.empty()) {
      video = std::make_unique<episode::VideoRecorder>(a->video, controller->specs().control_rate_hz);
      run.on_step = [&video](const episode::StepView& step) { video->Add(step.observation.views, step.overlay); };
    }
    const metrics::ResultRecord r = episode::RunEpisode(spec, a->seed, controller, run);
    std::printf("%s seed %llu, %s: %s after %.1f s simulated (%.1f s wall), %d/%d goal relations%s%s\n",
                spec.name.c_str(), static_cast<unsigned long long>(a->seed), r.controller.c_str(), r.outcome.c_str(),
                r.sim_time_s, r.wall_time_s, r.subgoals_reached, r.subgoals_total, r.failure_reason.empty() ? "" : ": ",
                r.failure_reason.c_str());
    if (video) std::printf("video: %s (%d frames)\n", a->video.c_str(), video->frames());
  });
}

}  // namespace

void SetHardwareRunner(HardwareRunner runner) { TheHardwareRunner() = std::move(runner); }

void AddEvalCommands(CLI::App& app) {
  AddEval(app);
  AddReport(app);
  AddRun(app);
}

}  // namespace tts::cli
