#include "harness/eval/sweep.h"

#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>

#include "controllers/registry.h"
#include "harness/config/data_path.h"
#include "harness/episode/episode_runner.h"
#include "harness/episode/provenance.h"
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

// Runs one episode in this (child) process and saves its result. Returns the exit code.
int RunJob(const Job& job, const SweepOptions& options) {
  try {
    std::unique_ptr<controllers::Controller> controller =
        controllers::MakeController(options.controller, options.controller_config);
    episode::RunOptions run;
    run.episode_index = job.episode;
    run.controller_config_path = options.controller_config;
    if (options.write_traces) run.trace_path = job.result_path.substr(0, job.result_path.size() - 5) + ".trace.jsonl";
    const metrics::ResultRecord record = episode::RunEpisode(job.spec, job.seed, controller.get(), run);
    metrics::SaveResultAtomically(record, job.result_path);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tts eval: %s seed %llu: %s\n", job.spec.name.c_str(),
                 static_cast<unsigned long long>(job.seed), e.what());
    return 3;
  }
}

// A worker died without a result: record it as an error so the table shows it.
void RecordCrash(const Job& job, const SweepOptions& options, const std::string& why) {
  metrics::ResultRecord r;
  r.scenario = job.spec.name;
  r.family = scenarios::ToString(job.spec.family);
  r.setting = scenarios::ToString(job.spec.setting);
  r.controller = options.controller;
  r.seed = job.seed;
  r.episode_index = job.episode;
  r.config_hash = "0";
  r.outcome = metrics::kOutcomeError;
  r.failure_reason = "error: worker " + why;
  r.error = "worker " + why;
  r.provenance = episode::CurrentProvenance();
  metrics::SaveResultAtomically(r, job.result_path);
}

class Progress {
 public:
  explicit Progress(int total) : total_(total), tty_(isatty(STDERR_FILENO)), start_(std::chrono::steady_clock::now()) {}
  void Done(const Job& job, const std::string& what) {
    ++done_;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double eta = done_ > 0 ? elapsed / done_ * (total_ - done_) : 0;
    if (tty_) {
      const int width = 30, filled = total_ > 0 ? width * done_ / total_ : width;
      std::fprintf(stderr, "\r[%s%s] %d/%d  %-14s seed %-6llu %-12s eta %4.0f s ", std::string(filled, '#').c_str(),
                   std::string(width - filled, '.').c_str(), done_, total_, job.spec.name.c_str(),
                   static_cast<unsigned long long>(job.seed), what.c_str(), eta);
      if (done_ == total_) std::fprintf(stderr, "\n");
    } else {
      std::fprintf(stderr, "[%d/%d] %s seed %llu: %s (eta %.0f s)\n", done_, total_, job.spec.name.c_str(),
                   static_cast<unsigned long long>(job.seed), what.c_str(), eta);
    }
  }

 private:
  int total_;
  int done_ = 0;
  bool tty_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace

std::string ScenarioPath(const std::string& name_or_path) {
  if (name_or_path.find('/') != std::string::npos || name_or_path.find(".yaml") != std::string::npos)
    return name_or_path;
  return config::ResolveDataPath("scenarios/settings/" + name_or_path + ".yaml");
}

std::string ResultPath(const std::string& out_dir, const std::string& controller, const std::string& scenario,
                       int episode, uint64_t seed) {
  char name[64];
  std::snprintf(name, sizeof name, "ep%03d_seed%llu.json", episode, static_cast<unsigned long long>(seed));
  return out_dir + "/" + controller + "/" + scenario + "/" + name;
}

SweepSummary RunSweep(const SweepOptions& options) {
  // Everything is checked before the first episode runs.
  controllers::MakeController(options.controller, options.controller_config);
  std::vector<Job> todo;
  SweepSummary summary;
  for (const std::string& s : options.scenarios) {
    const scenarios::ScenarioSpec spec = scenarios::LoadScenario(ScenarioPath(s));
    for (int i = 0; i < options.episodes; ++i) {
      Job job{spec, i, spec.EpisodeSeed(i), ""};
      job.result_path = ResultPath(options.out_dir, options.controller, spec.name, i, job.seed);
      ++summary.total;
      if (std::filesystem::exists(job.result_path)) {
        ++summary.already_done;
        continue;
      }
      todo.push_back(job);
    }
  }
  for (const Job& job : todo) std::filesystem::create_directories(std::filesystem::path(job.result_path).parent_path());

  Progress progress(static_cast<int>(todo.size()));
  std::map<pid_t, size_t> running;
  size_t next = 0;
  const pid_t parent = getpid();
  auto reap_one = [&] {
    int status = 0;
    const pid_t pid = wait(&status);
    if (pid <= 0) return;
    const Job& job = todo[running.at(pid)];
    running.erase(pid);
    ++summary.ran;
    if (!std::filesystem::exists(job.result_path)) {
      const std::string why = WIFSIGNALED(status) ? "killed by signal " + std::to_string(WTERMSIG(status))
                                                  : "exited with code " + std::to_string(WEXITSTATUS(status));
      RecordCrash(job, options, why);
      ++summary.crashed;
      progress.Done(job, "crashed");
      return;
    }
    const metrics::ResultRecord r = metrics::LoadResult(job.result_path);
    summary.succeeded += r.success;
    progress.Done(job, r.success ? "success" : r.outcome);
  };
  while (next < todo.size() || !running.empty()) {
    while (next < todo.size() && static_cast<int>(running.size()) < std::max(1, options.jobs)) {
      std::fflush(nullptr);
      const pid_t pid = fork();
      if (pid < 0) throw std::runtime_error("tts eval: fork failed");
      if (pid == 0) {
        // A worker dies with the sweep: a killed sweep leaves no orphans writing behind it.
        prctl(PR_SET_PDEATHSIG, SIGKILL);
        if (getppid() != parent) _exit(4);
        _exit(RunJob(todo[next], options));
      }
      running[pid] = next++;
    }
    reap_one();
  }
  return summary;
}

}  // namespace tts::eval
