#include "harness/eval/sweep.h"

#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <stdexcept>

#include "common/config/data_path.h"
#include "controllers/registry.h"
#include "harness/episode/episode_runner.h"
#include "harness/episode/provenance.h"
#include "harness/episode/resolved_config.h"
#include "harness/eval/output_lock.h"
#include "harness/process/progress.h"
#include "harness/process/worker_pool.h"
#include "metrics/result_record.h"
#include "scenarios/scenario_spec.h"

namespace tts::eval {
namespace {

struct Job {
  scenarios::ScenarioSpec spec;
  int episode = 0;
  uint64_t seed = 0;
  std::string result_path;
};

// An episode that ended before it had a result (it could not be built, or its worker died):
// an error result saying why, so the table and the summary show it.
void RecordError(const Job& job, const SweepOptions& options, const std::string& why) {
  metrics::ResultRecord r;
  r.scenario = job.spec.name;
  r.family = scenarios::ToString(job.spec.family);
  r.setting = scenarios::ToString(job.spec.setting);
  r.controller = options.controller;
  r.seed = job.seed;
  r.episode_index = job.episode;
  r.config_hash = "0";
  r.outcome = metrics::kOutcomeError;
  r.failure_reason = "error: " + why;
  r.error = why;
  r.provenance = episode::CurrentProvenance();
  metrics::SaveResultAtomically(r, job.result_path);
}

// How the episode of `job` runs (and what its record's config hash is made from).
episode::RunOptions JobRunOptions(const Job& job, const SweepOptions& options, const nlohmann::ordered_json& settings) {
  episode::RunOptions run;
  run.episode_index = job.episode;
  run.controller_config_path = options.controller_config;
  run.controller_overrides = options.controller_overrides;
  run.controller_settings = settings;
  if (options.write_traces) run.trace_path = job.result_path.substr(0, job.result_path.size() - 5) + ".trace.jsonl";
  return run;
}

// Runs one episode in this (child) process and saves its result. Returns the exit code.
int RunJob(const Job& job, const SweepOptions& options) {
  try {
    controllers::ConfiguredController made = controllers::MakeConfiguredController(
        options.controller, {options.controller_config, options.controller_overrides});
    const metrics::ResultRecord record =
        episode::RunEpisode(job.spec, job.seed, made.controller.get(), JobRunOptions(job, options, made.settings));
    metrics::SaveResultAtomically(record, job.result_path);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tts eval: %s seed %llu: %s\n", job.spec.name.c_str(),
                 static_cast<unsigned long long>(job.seed), e.what());
    try {
      RecordError(job, options, e.what());
    } catch (const std::exception&) {
      // Nothing more to do: the parent records the missing result as a crash.
    }
    return 3;
  }
}

enum class StoredResult { kDone, kOtherConfig, kUnreadable, kError };

// What an episode's existing result file means for a rerun: done (same config), made with
// another config (refused), unreadable (a truncated or corrupt file: run again) or an error
// (a crashed worker or a failed setup: tried again).
StoredResult CheckStoredResult(const std::string& path, const std::string& config_hash) {
  metrics::ResultRecord r;
  try {
    r = metrics::LoadResult(path);
  } catch (const std::exception&) {
    return StoredResult::kUnreadable;
  }
  if (r.outcome == metrics::kOutcomeError) return StoredResult::kError;
  return r.config_hash == config_hash ? StoredResult::kDone : StoredResult::kOtherConfig;
}

// A worker killed while it saved its result (the sweep killed, its workers with it) leaves
// RESULT.tmp.PID behind (metrics::SaveResultAtomically writes there, then renames). The
// episodes about to run are this sweep's alone (the output lock), so their leftovers go.
void RemoveHalfWritten(const std::vector<Job>& todo) {
  std::map<std::filesystem::path, std::set<std::string>> by_dir;
  for (const Job& job : todo) {
    const std::filesystem::path p(job.result_path);
    by_dir[p.parent_path()].insert(p.filename().string() + metrics::kResultTemporaryInfix);
  }
  const size_t infix = std::char_traits<char>::length(metrics::kResultTemporaryInfix);
  for (const auto& [dir, prefixes] : by_dir) {
    std::error_code ec;  // best effort: a leftover that cannot be removed is only clutter
    for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
      const std::string name = entry.path().filename().string();
      const size_t at = name.find(metrics::kResultTemporaryInfix);
      if (at != std::string::npos && prefixes.count(name.substr(0, at + infix)))
        std::filesystem::remove(entry.path(), ec);
    }
  }
}

}  // namespace

std::string ScenarioPath(const std::string& name_or_path) {
  if (name_or_path.find('/') != std::string::npos || name_or_path.find(".yaml") != std::string::npos)
    return config::ResolveInputPath(name_or_path);
  return config::ResolveDataPath("scenarios/settings/" + name_or_path + ".yaml");
}

std::string ResultPath(const std::string& out_dir, const std::string& controller, const std::string& scenario,
                       int episode, uint64_t seed) {
  char name[64];
  std::snprintf(name, sizeof name, "ep%03d_seed%llu.json", episode, static_cast<unsigned long long>(seed));
  return out_dir + "/" + controller + "/" + scenario + "/" + name;
}

int SweepSummary::errors() const {
  int n = 0;
  for (const auto& [why, count] : error_reasons) n += count;
  return n;
}

bool InShard(int job, int shard_index, int shard_count) {
  if (shard_count < 1 || shard_index < 0 || shard_index >= shard_count)
    throw std::invalid_argument("shard " + std::to_string(shard_index) + "/" + std::to_string(shard_count) +
                                ": expected 0 <= i < N");
  return job % shard_count == shard_index;
}

SweepSummary RunSweep(const SweepOptions& options) {
  // Everything is checked before the first episode runs.
  const controllers::ConfiguredController made = controllers::MakeConfiguredController(
      options.controller, {options.controller_config, options.controller_overrides});
  const controllers::ControllerSpecs specs = made.controller->specs();
  // Held until the sweep returns: a second sweep of this controller and shard into the folder is
  // refused before it looks at what is done.
  const OutputLock lock(options.out_dir, options.controller, options.shard_index, options.shard_count);
  std::vector<Job> todo;
  SweepSummary summary;
  std::vector<std::string> other_config;  // stored results of another resolved config
  int k = options.shard_offset - 1;
  for (const std::string& s : options.scenarios) {
    const scenarios::ScenarioSpec spec = scenarios::LoadScenario(ScenarioPath(s));
    for (int i = options.first_episode; i < options.first_episode + options.episodes; ++i) {
      if (!InShard(++k, options.shard_index, options.shard_count)) continue;
      Job job{spec, i, spec.EpisodeSeed(i), ""};
      job.result_path = ResultPath(options.out_dir, options.controller, spec.name, i, job.seed);
      ++summary.total;
      if (std::filesystem::exists(job.result_path)) {
        const std::string hash = episode::ResolvedConfigHash(spec, specs, JobRunOptions(job, options, made.settings));
        switch (CheckStoredResult(job.result_path, hash)) {
          case StoredResult::kDone:
            ++summary.already_done;
            continue;
          case StoredResult::kOtherConfig:
            other_config.push_back(job.result_path);
            continue;
          case StoredResult::kUnreadable:
            std::fprintf(stderr, "tts eval: %s is not a readable result; running the episode again\n",
                         job.result_path.c_str());
            ++summary.redone_unreadable;
            break;
          case StoredResult::kError:
            ++summary.retried_errors;
            break;
        }
      }
      todo.push_back(job);
    }
  }
  if (!other_config.empty()) {
    throw MixedResultsError(options.out_dir + " holds " + std::to_string(other_config.size()) +
                            " result(s) of another config (e.g. " + other_config.front() +
                            "): the scenario, scene, physics, cameras or controller settings differ from this "
                            "run's; write to a new --out, or delete those results to run them again");
  }
  for (const Job& job : todo) std::filesystem::create_directories(std::filesystem::path(job.result_path).parent_path());
  RemoveHalfWritten(todo);

  process::Progress progress(static_cast<int>(todo.size()));
  auto label = [](const Job& job) { return job.spec.name + " seed " + std::to_string(job.seed); };
  process::WorkerPool pool(options.jobs);
  size_t next = 0;
  while (next < todo.size() || pool.running() > 0) {
    while (next < todo.size() && !pool.full()) {
      const size_t i = next++;
      pool.Start(static_cast<int>(i), [&, i] { return RunJob(todo[i], options); });
    }
    const process::WorkerExit exit = pool.WaitOne();
    const Job& job = todo[static_cast<size_t>(exit.job)];
    ++summary.ran;
    if (!std::filesystem::exists(job.result_path)) {
      const std::string why = exit.exited_zero ? "exited without a result" : exit.why;
      RecordError(job, options, "worker " + why);
      ++summary.crashed;
      ++summary.error_reasons["worker " + why];
      progress.Done(label(job), "crashed");
      continue;
    }
    const metrics::ResultRecord r = metrics::LoadResult(job.result_path);
    summary.succeeded += r.success;
    if (r.outcome == metrics::kOutcomeError) ++summary.error_reasons[r.error];
    progress.Done(label(job), r.success ? "success" : r.outcome);
  }
  return summary;
}

}  // namespace tts::eval
