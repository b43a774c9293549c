#pragma once
// Shared fixtures of the metrics tests: a temporary directory and a hand-made set of records
// whose Table I is worked out by hand in table1_test.cc.

#include <unistd.h>

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "metrics/result_record.h"

namespace tts::metrics::testing {

// A fresh directory under the system temp dir, removed with everything in it on destruction.
class ScopedTempDir {
 public:
  ScopedTempDir() {
    static std::atomic<int> counter{0};
    path_ = std::filesystem::temp_directory_path() /
            ("tts_metrics_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScopedTempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScopedTempDir(const ScopedTempDir&) = delete;
  ScopedTempDir& operator=(const ScopedTempDir&) = delete;

  std::string path() const { return path_.string(); }
  std::string File(const std::string& relative) const { return (path_ / relative).string(); }

 private:
  std::filesystem::path path_;
};

inline void WriteText(const std::string& path, const std::string& text) {
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

// A valid record; failures get outcome and reason from the arguments.
inline ResultRecord MakeRecord(const std::string& controller, const std::string& family, const std::string& setting,
                               std::uint64_t seed, bool success, const std::string& outcome = kOutcomeSuccess,
                               const std::string& reason = "", bool privileged = false) {
  ResultRecord r;
  r.scenario = family + "_" + setting;
  r.family = family;
  r.setting = setting;
  r.controller = controller;
  r.privileged = privileged;
  r.seed = seed;
  r.episode_index = static_cast<int>(seed);
  r.config_hash = "0123abcd";
  r.resolved_config = {{"controller", {{"name", controller}}}, {"seed", seed}};
  r.success = success;
  r.outcome = success ? kOutcomeSuccess : outcome;
  r.failure_reason = success ? "" : reason;
  r.error = r.outcome == kOutcomeError ? reason : "";
  r.subgoals_total = 5;
  r.subgoals_reached = success ? 5 : 2;
  r.sim_time_s = 12.5;
  r.wall_time_s = 3.25;
  r.provenance = {"58809ee", "host-1", "Test CPU @ 2.0GHz", "2025-01-31T12:00:00Z", "0.1.0"};
  return r;
}

inline const char* kGoalNeverHeld = "time limit: goal (red_block, on, table) never held";

// The hand-made set:
//   tts (not privileged): dsb/seen 2 of 3 (seed 2 timed out, kGoalNeverHeld);
//                         dpp/unseen 1 of 2 (seed 11 error: physics blow-up)
//   expert (privileged):  dsb/seen 2 of 2, ss/seen 1 of 1, dpp/perturbed 3 of 4 (seed 40
//                         declared failure)
//   bc (not privileged):  ss/unseen 0 of 4 (seeds 5, 1, 9, 3, time limits differing only in
//                         numbers)
//   + one ss/perturbed record of tts, which is in no Table I column.
inline std::vector<ResultRecord> HandMadeRecords() {
  const std::string tl = kOutcomeTimeLimit;
  std::vector<ResultRecord> v = {
      MakeRecord("tts", "dsb", "seen", 1, true),
      MakeRecord("tts", "dsb", "seen", 2, false, tl, kGoalNeverHeld),
      MakeRecord("tts", "dsb", "seen", 3, true),
      MakeRecord("tts", "dpp", "unseen", 10, true),
      MakeRecord("tts", "dpp", "unseen", 11, false, kOutcomeError, "error: physics blow-up: body 3 speed 1.5e+03 m/s"),
      MakeRecord("expert", "dsb", "seen", 1, true, "", "", true),
      MakeRecord("expert", "dsb", "seen", 2, true, "", "", true),
      MakeRecord("expert", "ss", "seen", 1, true, "", "", true),
      MakeRecord("expert", "dpp", "perturbed", 40, false, kOutcomeDeclaredFailure,
                 "declared failure: no grasp after 3 attempts", true),
      MakeRecord("expert", "dpp", "perturbed", 41, true, "", "", true),
      MakeRecord("expert", "dpp", "perturbed", 42, true, "", "", true),
      MakeRecord("expert", "dpp", "perturbed", 43, true, "", "", true),
      MakeRecord("bc", "ss", "unseen", 5, false, tl, "time limit: 2 of 11 subgoals at t = 40 s"),
      MakeRecord("bc", "ss", "unseen", 1, false, tl, "time limit: 3 of 11 subgoals at t = 40 s"),
      MakeRecord("bc", "ss", "unseen", 9, false, tl, "time limit: 0 of 11 subgoals at t = 40 s"),
      MakeRecord("bc", "ss", "unseen", 3, false, tl, "time limit: 1 of 11 subgoals at t = 40 s"),
      MakeRecord("tts", "ss", "perturbed", 1, true),
  };
  return v;
}

}  // namespace tts::metrics::testing
