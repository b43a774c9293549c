// Sweep files, shards and merging: bad files are refused naming the key; shards partition the
// episodes; a sharded sweep gives the same results as one unsharded tts eval; a missing shard
// shows in the report; a rerun skips what is done.

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/config/data_path.h"
#include "common/config/yaml_config.h"
#include "harness/eval/sweep.h"
#include "harness/eval/sweep_spec.h"
#include "metrics/result_record.h"
#include "tests/support/cli_run.h"

namespace tts::eval {
namespace {

namespace fs = std::filesystem;
using testing::Tts;

std::string Dir(const std::string& name) {
  const std::string dir = ::testing::TempDir() + "/" + name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// A copy of a setting that ends after `seconds`: quick episodes.
std::string ShortScenario(const std::string& dir, const std::string& setting, double seconds) {
  std::ifstream in(config::ResolveDataPath("scenarios/settings/" + setting + ".yaml"));
  std::stringstream out;
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("time_limit_s:", 0) != 0) out << line << "\n";
  out << "time_limit_s: " << seconds << "\n";
  const std::string path = dir + "/" + setting + "_short.yaml";
  std::ofstream(path) << out.str();
  return path;
}

std::string Write(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

std::string LoadError(const std::string& text) {
  const std::string path = Write(::testing::TempDir() + "/bad_sweep.yaml", text);
  try {
    LoadSweepSpec(path);
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(SweepSpec, BadFilesAreRefusedNamingTheKey) {
  const std::string ok = "name: t\ncontrollers: [{controller: idle}]\nsettings: [ss_seen]\nepisodes: 2\n";
  EXPECT_EQ(LoadError(ok), "");
  EXPECT_NE(LoadError(ok + "shard: 2\n").find("unknown key 'shard'"), std::string::npos);
  EXPECT_NE(LoadError(ok + "shards: 0\n").find("key 'shards'"), std::string::npos);
  EXPECT_NE(LoadError("name: t\ncontrollers: [{controller: idle}, {controller: idle}]\nsettings: [ss_seen]\n"
                      "episodes: 2\n")
                .find("a label of its own"),
            std::string::npos);
  EXPECT_NE(LoadError("name: t\ncontrollers: [{controller: idle}]\nsettings: [nosuch]\nepisodes: 2\n")
                .find("key 'settings[0]'"),
            std::string::npos);
  EXPECT_NE(LoadError("name: t\ncontrollers: [{controller: idle, confg: x}]\nsettings: [ss_seen]\nepisodes: 2\n")
                .find("unknown key 'controllers[0].confg'"),
            std::string::npos);
  EXPECT_NE(LoadError(ok + "slurm: {time_limit: soon}\n").find("key 'slurm.time_limit'"), std::string::npos);
}

TEST(SweepSpec, TheNightlySweepLoadsAndPlans) {
  const SweepSpec s = LoadSweepSpec(config::ResolveDataPath("sweeps/nightly.yaml"));
  EXPECT_EQ(s.CellCount(), 14);
  const testing::CliRun r = Tts("sweep plan " + config::ResolveDataPath("sweeps/nightly.yaml"));
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("14 cells, 20 episodes each, 280 episodes in 4 shards"), std::string::npos) << r.out;
}

TEST(Shards, PartitionTheJobs) {
  for (int n : {1, 3, 7}) {
    std::set<int> seen;
    for (int k = 0; k < 50; ++k) {
      int owners = 0;
      for (int i = 0; i < n; ++i) owners += InShard(k, i, n);
      EXPECT_EQ(owners, 1) << "job " << k << " of " << n << " shards";
    }
  }
  EXPECT_THROW(InShard(0, 3, 3), std::invalid_argument);
}

// The records of a folder by (scenario, seed), without what differs between runs (wall
// time, provenance), and the traces' texts.
std::map<std::string, std::string> Results(const std::string& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.find(".trace.jsonl") != std::string::npos) {
      std::ifstream f(e.path());
      std::stringstream t;
      t << f.rdbuf();
      out["trace " + e.path().parent_path().filename().string() + "/" + name] = t.str();
    } else if (name.size() > 5 && name.substr(name.size() - 5) == ".json" && name.rfind("ep", 0) == 0) {
      metrics::ResultRecord r = metrics::LoadResult(e.path().string());
      r.wall_time_s = 0;
      r.provenance = {};
      out["record " + r.controller + "/" + r.scenario + "/" + std::to_string(r.seed)] = metrics::ToJson(r);
    }
  }
  return out;
}

TEST(SweepRun, ShardedSweepEqualsOneEvalAndAMissingShardIsReported) {
  const std::string dir = Dir("sweep_shards");
  const std::string ss = ShortScenario(dir, "ss_seen", 2.0), dpp = ShortScenario(dir, "dpp_seen", 2.0);
  const std::string file = Write(dir + "/small.yaml",
                                 "name: small\ncontrollers:\n  - {controller: idle}\n"
                                 "settings: [" +
                                     ss + ", " + dpp + "]\nepisodes: 3\nshards: 4\n");
  const testing::CliRun run = Tts("sweep run " + file + " --out " + dir + "/out --jobs 2");
  ASSERT_EQ(run.exit_code, 0) << run.out;
  EXPECT_NE(run.out.find("6 episodes, 0 missing"), std::string::npos) << run.out;

  // Each shard its own folder; together exactly the episodes of one unsharded eval.
  std::set<std::string> shard_files;
  int shards_with_results = 0;
  for (int i = 0; i < 4; ++i) {
    const std::string shard = dir + "/out/shards/shard_000" + std::to_string(i);
    ASSERT_TRUE(fs::exists(shard + "/shard.json")) << shard;
    int here = 0;
    for (const auto& e : fs::recursive_directory_iterator(shard))
      if (e.path().extension() == ".json" && e.path().filename() != "shard.json") {
        EXPECT_TRUE(shard_files
                        .insert(e.path().filename().string() +
                                e.path().parent_path().string().substr(e.path().parent_path().string().rfind('/')))
                        .second)
            << "in two shards: " << e.path();
        ++here;
      }
    shards_with_results += here > 0;
  }
  EXPECT_EQ(shard_files.size(), 6u);
  EXPECT_EQ(shards_with_results, 4);
  const testing::CliRun eval =
      Tts("eval --scenario " + ss + " " + dpp + " --controller idle --episodes 3 --jobs 2 --out " + dir + "/eval");
  ASSERT_EQ(eval.exit_code, 0) << eval.out;
  EXPECT_EQ(Results(dir + "/out/shards"), Results(dir + "/eval"));

  // Rerun: nothing to do.
  const testing::CliRun again = Tts("sweep shard " + file + " --out " + dir + "/out --index 1");
  ASSERT_EQ(again.exit_code, 0) << again.out;
  std::ifstream shard_record(dir + "/out/shards/shard_0001/shard.json");
  const nlohmann::json runs = nlohmann::json::parse(shard_record)["runs"];
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[1]["ran"], 0);
  EXPECT_EQ(runs[1]["already_done"], runs[0]["ran"]);

  // A shard that failed: its episodes show as missing, the merge says so.
  fs::remove_all(dir + "/out/shards/shard_0002");
  const testing::CliRun merge = Tts("sweep merge " + file + " --out " + dir + "/out");
  ASSERT_EQ(merge.exit_code, 0) << merge.out;
  std::ifstream merged_file(dir + "/out/merged.json");
  const nlohmann::json merged = nlohmann::json::parse(merged_file);
  EXPECT_FALSE(merged["complete"].get<bool>());
  EXPECT_GE(merged["missing_episodes"].get<int>(), 1);
  std::ifstream md(dir + "/out/sweep.md");
  std::stringstream text;
  text << md.rdbuf();
  EXPECT_NE(text.str().find("INCOMPLETE"), std::string::npos) << text.str();
  EXPECT_NE(text.str().find("(shard 2)"), std::string::npos) << text.str();
  EXPECT_NE(text.str().find("shard 2: **never ran**"), std::string::npos) << text.str();
}

}  // namespace
}  // namespace tts::eval
