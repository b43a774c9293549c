#include "metrics/result_record.h"

#include <filesystem>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/metrics/metrics_test_util.h"

namespace tts::metrics {
namespace {

using testing::MakeRecord;
using testing::ScopedTempDir;
using testing::WriteText;

// Every field set to something other than its default.
ResultRecord FullRecord() {
  ResultRecord r;
  r.scenario = "dsb_perturbed";
  r.family = "dsb";
  r.setting = "perturbed";
  r.controller = "tts";
  r.privileged = true;
  r.seed = std::numeric_limits<std::uint64_t>::max();
  r.episode_index = 17;
  r.config_hash = "9f86d081884c7d65";
  r.resolved_config =
      nlohmann::ordered_json::parse(R"({"zeta": 1, "alpha": {"list": [1, 2.5, "x"], "flag": false}, "name": "dsb"})");
  r.success = false;
  r.outcome = "error";
  r.failure_reason = "error: physics blow-up: body 3";
  r.subgoals_reached = 4;
  r.subgoals_total = 12;
  r.sim_time_s = 41.0 / 3.0;
  r.wall_time_s = 0.1 + 0.2;
  r.error = "physics blow-up: body 3 velocity 1e5 m/s";
  r.perturbations = {{"more_frogs", "full", 1, 1, {"added 2 frogs to left_pan (now 6 frogs, 0.150 kg)"}},
                     {"fewer_frogs", "none", 0, 1, {}}};
  r.provenance = {"58809ee", "node-7", "AMD EPYC 7B13", "2025-02-01T08:30:00Z", "0.1.0"};
  return r;
}

std::string ThrownMessage(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a std::runtime_error";
  return "";
}

TEST(ResultRecord, JsonRoundTripKeepsEveryField) {
  const ResultRecord r = FullRecord();
  const std::string text = ToJson(r);
  const ResultRecord back = ResultFromJson(text, "<string>");
  EXPECT_EQ(back.schema_version, 2);
  EXPECT_EQ(back.scenario, r.scenario);
  EXPECT_EQ(back.family, r.family);
  EXPECT_EQ(back.setting, r.setting);
  EXPECT_EQ(back.controller, r.controller);
  EXPECT_EQ(back.privileged, r.privileged);
  EXPECT_EQ(back.seed, r.seed);
  EXPECT_EQ(back.episode_index, r.episode_index);
  EXPECT_EQ(back.config_hash, r.config_hash);
  EXPECT_EQ(back.resolved_config, r.resolved_config);
  EXPECT_EQ(back.resolved_config.begin().key(), "zeta");  // config key order kept
  EXPECT_EQ(back.success, r.success);
  EXPECT_EQ(back.outcome, r.outcome);
  EXPECT_EQ(back.failure_reason, r.failure_reason);
  EXPECT_EQ(back.subgoals_reached, r.subgoals_reached);
  EXPECT_EQ(back.subgoals_total, r.subgoals_total);
  EXPECT_EQ(back.sim_time_s, r.sim_time_s);  // exactly: doubles are printed round-trip
  EXPECT_EQ(back.wall_time_s, r.wall_time_s);
  EXPECT_EQ(back.error, r.error);
  EXPECT_EQ(back.perturbations, r.perturbations);
  EXPECT_EQ(back.provenance.commit, r.provenance.commit);
  EXPECT_EQ(back.provenance.host, r.provenance.host);
  EXPECT_EQ(back.provenance.cpu, r.provenance.cpu);
  EXPECT_EQ(back.provenance.start_time_utc, r.provenance.start_time_utc);
  EXPECT_EQ(back.provenance.tts_version, r.provenance.tts_version);
  EXPECT_EQ(back, r);
  EXPECT_EQ(ToJson(back), text);
}

TEST(ResultRecord, JsonHasStableKeyOrder) {
  const std::string text = ToJson(FullRecord());
  const std::vector<std::string> keys = {"schema_version",
                                         "scenario",
                                         "family",
                                         "setting",
                                         "controller",
                                         "privileged",
                                         "seed",
                                         "episode_index",
                                         "config_hash",
                                         "resolved_config",
                                         "success",
                                         "outcome",
                                         "failure_reason",
                                         "subgoals_reached",
                                         "subgoals_total",
                                         "sim_time_s",
                                         "wall_time_s",
                                         "\"error\"",
                                         "perturbations",
                                         "provenance",
                                         "commit",
                                         "host",
                                         "cpu",
                                         "start_time_utc",
                                         "tts_version"};
  std::size_t previous = 0;
  for (const std::string& k : keys) {
    const std::string needle = k.front() == '"' ? k + ":" : "\"" + k + "\":";
    const std::size_t at = text.find(needle, previous);
    ASSERT_NE(at, std::string::npos) << needle << " not found in order in\n" << text;
    previous = at;
  }
  EXPECT_EQ(text.substr(0, 24), "{\n  \"schema_version\": 2,");
  EXPECT_EQ(text.back(), '\n');
}

TEST(ResultRecord, MissingKeyErrorNamesFileAndKey) {
  ScopedTempDir dir;
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(ToJson(FullRecord()));
  j.erase("seed");
  const std::string path = dir.File("episode_3.json");
  WriteText(path, j.dump(2));
  const std::string msg = ThrownMessage([&] { LoadResult(path); });
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_NE(msg.find("'seed'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("missing"), std::string::npos) << msg;
}

TEST(ResultRecord, MissingNestedKeyIsNamedWithItsPath) {
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(ToJson(FullRecord()));
  j["provenance"].erase("host");
  const std::string msg = ThrownMessage([&] { ResultFromJson(j.dump(), "r.json"); });
  EXPECT_NE(msg.find("r.json"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'provenance.host'"), std::string::npos) << msg;
}

TEST(ResultRecord, WrongTypeSaysWhatWasExpectedAndWhatCame) {
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(ToJson(FullRecord()));
  j["seed"] = "seven";
  std::string msg = ThrownMessage([&] { ResultFromJson(j.dump(), "a.json"); });
  EXPECT_NE(msg.find("a.json: key 'seed': expected a non-negative integer, got string"), std::string::npos) << msg;
  j["seed"] = -3;
  msg = ThrownMessage([&] { ResultFromJson(j.dump(), "a.json"); });
  EXPECT_NE(msg.find("'seed'"), std::string::npos) << msg;
  j["seed"] = 3;
  j["sim_time_s"] = true;
  msg = ThrownMessage([&] { ResultFromJson(j.dump(), "a.json"); });
  EXPECT_NE(msg.find("'sim_time_s': expected a number"), std::string::npos) << msg;
}

TEST(ResultRecord, MalformedJsonErrorNamesTheSource) {
  const std::string text = ToJson(FullRecord());
  const std::string msg = ThrownMessage([&] { ResultFromJson(text.substr(0, text.size() / 2), "half.json"); });
  EXPECT_EQ(msg.rfind("half.json: not valid JSON", 0), 0u) << msg;
  EXPECT_NE(ThrownMessage([] { ResultFromJson("[1, 2]", "arr.json"); }).find("arr.json"), std::string::npos);
}

TEST(ResultRecord, InvalidValuesAreRejectedWithTheKey) {
  struct Case {
    std::string key;
    nlohmann::ordered_json value;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {"schema_version", 3, "key 'schema_version': expected 1 or 2, got 3"},
      {"family", "xyz", "key 'family': expected one of \"dsb\"|\"ss\"|\"dpp\", got \"xyz\""},
      {"setting", "novel", "key 'setting'"},
      {"outcome", "crashed", "key 'outcome'"},
      {"success", true, "key 'success': is true but outcome is \"error\""},
      {"config_hash", "not-hex", "key 'config_hash'"},
      {"subgoals_reached", 13, "key 'subgoals_reached': expected in [0, subgoals_total = 12]"},
      {"wall_time_s", -1.0, "key 'wall_time_s'"},
      {"resolved_config", nlohmann::ordered_json::array(), "key 'resolved_config'"},
  };
  for (const Case& c : cases) {
    nlohmann::ordered_json j = nlohmann::ordered_json::parse(ToJson(FullRecord()));
    j[c.key] = c.value;
    const std::string msg = ThrownMessage([&] { ResultFromJson(j.dump(), "x.json"); });
    EXPECT_NE(msg.find("x.json: " + c.expected), std::string::npos) << "for " << c.key << ": " << msg;
  }
}

TEST(ResultRecord, UnknownKeysAreIgnored) {
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(ToJson(FullRecord()));
  j["added_by_a_newer_writer"] = 1;
  EXPECT_EQ(ResultFromJson(j.dump(), "x.json"), FullRecord());
}

TEST(ResultRecord, ToJsonRejectsAnInvalidRecord) {
  ResultRecord r = MakeRecord("tts", "dsb", "seen", 1, true);
  r.failure_reason = "should be empty";
  EXPECT_THROW(ToJson(r), std::invalid_argument);
  r = MakeRecord("tts", "dsb", "seen", 1, false, kOutcomeTimeLimit, "time limit");
  r.error = "only with outcome error";
  EXPECT_THROW(ValidateResult(r), std::invalid_argument);
  EXPECT_NO_THROW(ValidateResult(MakeRecord("tts", "dsb", "seen", 1, true)));
}

TEST(SaveResultAtomically, WritesTheRecordAndLeavesNoTemporaryFiles) {
  ScopedTempDir dir;
  const std::string path = dir.File("tts/dsb_seen/seed_1.json");  // parents do not exist yet
  ResultRecord r = FullRecord();
  SaveResultAtomically(r, path);
  EXPECT_EQ(LoadResult(path), r);
  r.episode_index = 18;
  SaveResultAtomically(r, path);  // replaces the file
  EXPECT_EQ(LoadResult(path), r);

  std::vector<std::string> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir.path()))
    if (e.is_regular_file()) files.push_back(e.path().filename().string());
  EXPECT_EQ(files, std::vector<std::string>{"seed_1.json"});
}

TEST(SaveResultAtomically, InvalidRecordTouchesNothing) {
  ScopedTempDir dir;
  ResultRecord r = FullRecord();
  r.family = "nope";
  EXPECT_THROW(SaveResultAtomically(r, dir.File("r.json")), std::invalid_argument);
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

TEST(SaveResultAtomically, UnwritablePathThrowsAndCleansUp) {
  ScopedTempDir dir;
  std::filesystem::create_directories(dir.File("taken.json"));  // a directory at the target
  const std::string msg = ThrownMessage([&] { SaveResultAtomically(FullRecord(), dir.File("taken.json")); });
  EXPECT_NE(msg.find("taken.json"), std::string::npos) << msg;
  for (const auto& e : std::filesystem::directory_iterator(dir.path())) EXPECT_EQ(e.path().filename(), "taken.json");
}

TEST(LoadResultsDir, SkipsUnreadableFilesAndDeduplicates) {
  ScopedTempDir dir;
  const ResultRecord a = MakeRecord("tts", "dsb", "seen", 1, true);
  ResultRecord a_again = a;  // same (scenario, controller, seed), later in path order
  a_again.config_hash = "ffff";
  a_again.episode_index = 99;
  const ResultRecord b = MakeRecord("tts", "dsb", "seen", 2, false, kOutcomeTimeLimit, "t");
  const ResultRecord c = MakeRecord("expert", "dsb", "seen", 1, true, "", "", true);
  SaveResultAtomically(a, dir.File("a/1.json"));
  SaveResultAtomically(a_again, dir.File("b/1.json"));
  SaveResultAtomically(b, dir.File("a/2.json"));
  SaveResultAtomically(c, dir.File("a/deeper/still/3.json"));
  const std::string truncated = ToJson(b).substr(0, 50);
  WriteText(dir.File("a/truncated.json"), truncated);
  WriteText(dir.File("a/notes.txt"), "not a result");
  WriteText(dir.File("a/9.json.tmp.1234"), truncated);  // a killed writer's leftover

  std::vector<std::string> warnings;
  LoadStats stats;
  const std::vector<ResultRecord> records = LoadResultsDir(dir.path(), &warnings, &stats);
  ASSERT_EQ(records.size(), 3u);
  EXPECT_EQ(records[0], a);  // a/1.json sorts before b/1.json
  EXPECT_EQ(records[1], b);
  EXPECT_EQ(records[2], c);
  EXPECT_EQ(stats.files_found, 5);
  EXPECT_EQ(stats.files_skipped, 1);
  EXPECT_EQ(stats.duplicates, 1);

  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_NE(warnings[0].find(dir.File("a/truncated.json")), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find("not valid JSON"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[1].find(dir.File("b/1.json")), std::string::npos) << warnings[1];
  EXPECT_NE(warnings[1].find("config_hash differs"), std::string::npos) << warnings[1];

  // Warnings may be discarded.
  EXPECT_EQ(LoadResultsDir(dir.path(), nullptr).size(), 3u);
}

TEST(LoadResultsDir, MissingDirectoryThrows) {
  ScopedTempDir dir;
  EXPECT_THROW(LoadResultsDir(dir.File("absent"), nullptr), std::runtime_error);
}

TEST(ResultRecord, PerturbationsRoundTripAndAreValidated) {
  ResultRecord r = testing::MakeRecord("expert", "dpp", "perturbed", 7000, true);
  r.perturbations = {{"snatch", "full", 1, 1, {"took potato out of the gripper"}}};
  EXPECT_EQ(ResultFromJson(ToJson(r), "<string>"), r);
  EXPECT_TRUE(r.FullyPerturbed());
  r.perturbations[0].realized = "half";
  EXPECT_THROW(ToJson(r), std::invalid_argument);
  r.perturbations[0] = {"snatch", "none", 1, 1, {}};
  EXPECT_THROW(ToJson(r), std::invalid_argument);  // none means it never fired
  r.perturbations[0] = {"snatch", "partial", 2, 1, {}};
  EXPECT_THROW(ToJson(r), std::invalid_argument);  // more firings than it may have
  r.perturbations[0] = {"snatch", "partial", 1, 2, {"took it once"}};
  EXPECT_FALSE(r.FullyPerturbed());
  EXPECT_EQ(ResultFromJson(ToJson(r), "<string>"), r);
}

TEST(ResultRecord, Version1RecordsAreReadWithoutPerturbations) {
  ResultRecord r = testing::MakeRecord("expert", "ss", "seen", 3000, true);
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(ToJson(r));
  j["schema_version"] = 1;
  j.erase("perturbations");
  const ResultRecord back = ResultFromJson(j.dump(), "<v1>");
  EXPECT_TRUE(back.perturbations.empty());
  EXPECT_EQ(back.seed, 3000u);
}

}  // namespace
}  // namespace tts::metrics
