#pragma once
// Running a sweep file (sweep_spec.h) shard by shard and merging the shards into one report.
//
// Layout under the output folder DIR:
//   DIR/shards/shard_IIII/<label>/<controller>/<scenario>/epNNN_seedS.json (+ .trace.jsonl)
//   DIR/shards/shard_IIII/shard.json   the shard's runs: host, start, wall time, counts
//   DIR/merged.json                    cells, resolved configs, provenance, shard map
//   DIR/sweep.md, DIR/sweep.csv        the tables a person reads
// Shard i holds job k of every cell (settings in order, episodes in order) with k mod N = i,
// so the same episode always lands in the same shard and no seed is in two. A rerun of a
// shard skips its finished episodes. The merge lists every planned episode without a result
// (a failed or never-run shard) instead of leaving it out of the table.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "harness/eval/sweep_spec.h"

namespace tts::eval {

std::string ShardDir(const std::string& out_dir, int shard);

// Checks every controller config and setting of the sweep (throws config::ConfigError or
// std::invalid_argument) and gives the plan: cells, episodes, shards and their sizes.
nlohmann::ordered_json PlanSweep(const SweepSpec& spec);

// Runs shard `shard` of every cell in `jobs` worker processes. Returns the number of episodes
// of the shard that crashed their worker (recorded as errors).
int RunShard(const SweepSpec& spec, int shard, const std::string& out_dir, int jobs);

// The shards with a planned episode that has no result yet, in order.
std::vector<int> IncompleteShards(const SweepSpec& spec, const std::string& out_dir);

// Reads every shard's results and writes merged.json and the reports of the sweep file.
// Returns the merged document.
nlohmann::ordered_json MergeSweep(const SweepSpec& spec, const std::string& out_dir);

// The Markdown and CSV tables of a merged document.
std::string SweepMarkdown(const nlohmann::ordered_json& merged);
std::string SweepCsv(const nlohmann::ordered_json& merged);

}  // namespace tts::eval
