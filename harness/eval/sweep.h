#pragma once
// An evaluation sweep: every (scenario, episode) of a controller, run in worker processes,
// one result file per episode written atomically as it finishes. Rerunning the same sweep
// resumes: episodes whose result file exists are skipped, so nothing is lost or run twice
// after a worker or the whole sweep was killed. A worker that crashes leaves an error result
// and the sweep goes on. On a rerun, a stored result counts as done only if it is readable,
// not an error, and of the same resolved config; unreadable and error results are run again,
// and results of another config make the rerun refuse (MixedResultsError).

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace tts::eval {

struct SweepOptions {
  std::vector<std::string> scenarios;  // setting names (scenarios/settings/<name>.yaml) or paths
  std::string controller;
  std::string controller_config;                  // YAML, or empty for the defaults
  std::vector<std::string> controller_overrides;  // key.path=value, over the config (tts eval --set)
  int episodes = 20;                              // per scenario
  int jobs = 1;                                   // worker processes at once
  std::string out_dir;
  bool write_traces = true;
  // Of the (scenario, episode) jobs in order (scenarios as given, episodes in order), job k
  // belongs to shard k mod shard_count: deterministic, disjoint and complete over the shards.
  // (A sweep file of several controllers numbers its jobs on across them: job k of this
  // controller is job k + shard_offset of the sweep, which keeps the shards even.)
  int shard_index = 0;
  int shard_count = 1;
  int shard_offset = 0;
  int first_episode = 0;  // episodes first_episode .. first_episode + episodes - 1
};

// The shard of job k (above). Throws std::invalid_argument unless 0 <= index < count.
bool InShard(int job, int shard_index, int shard_count);

struct SweepSummary {
  int total = 0;         // of this shard
  int already_done = 0;  // skipped: their result exists, of the same config
  int ran = 0;
  int succeeded = 0;          // of those run now
  int crashed = 0;            // workers that died without a result (recorded as errors)
  int redone_unreadable = 0;  // result files that could not be read, run again
  int retried_errors = 0;     // stored error results, run again
  // Episodes of this run that ended in an error (crashed workers included), by reason.
  std::map<std::string, int> error_reasons;
  int errors() const;
};

// A rerun into a folder whose stored results were made with another resolved config
// (harness/episode/resolved_config.h): refused before anything runs.
class MixedResultsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A setting name (scenarios/settings/<name>.yaml under the data root) or a path, as a path.
std::string ScenarioPath(const std::string& name_or_path);

// Paths of one episode's files under out_dir.
std::string ResultPath(const std::string& out_dir, const std::string& controller, const std::string& scenario,
                       int episode, uint64_t seed);

// Throws config::ConfigError for a bad scenario or controller config before anything runs.
SweepSummary RunSweep(const SweepOptions& options);

}  // namespace tts::eval
