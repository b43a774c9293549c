#pragma once
// The result of one episode, as the runner writes it: one JSON file per episode, read back by
// the evaluator to build the tables. A record carries what it takes to trace a number in a
// table back to a run: scenario, controller, seed, config hash and the resolved config itself,
// and the machine and commit it ran on.
//
// File format (schema_version 2), keys in this order:
//   schema_version, scenario, family, setting, controller, privileged, seed, episode_index,
//   config_hash, resolved_config, success, outcome, failure_reason, subgoals_reached,
//   subgoals_total, sim_time_s, wall_time_s, error,
//   perturbations [ { name, realized, firings, expected_firings, what [..] } ],
//   provenance { commit, host, cpu, start_time_utc, tts_version }
// Unknown keys are ignored on reading (a newer writer may add some); missing keys are errors.
// Version 1 (before perturbations were recorded) is still read, with no perturbations.

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace tts::metrics {

inline constexpr int kResultSchemaVersion = 2;

// Valid values of the string-typed enumerations.
inline constexpr const char* kFamilies[] = {"dsb", "ss", "dpp"};
inline constexpr const char* kSettings[] = {"seen", "unseen", "perturbed", "human"};
inline constexpr const char* kOutcomeSuccess = "success";
inline constexpr const char* kOutcomeTimeLimit = "time_limit";
inline constexpr const char* kOutcomeDeclaredFailure = "declared_failure";
inline constexpr const char* kOutcomeError = "error";
inline constexpr const char* kRealized[] = {"full", "partial", "none"};

// A scripted perturbation of the episode's scenario and how much of it happened: "full" (every
// firing it may have, each in full), "partial" or "none" (it never fired).
struct PerturbationRecord {
  std::string name;
  std::string realized;
  int firings = 0;
  int expected_firings = 1;
  std::vector<std::string> what;  // what each firing did
};
bool operator==(const PerturbationRecord& a, const PerturbationRecord& b);

// Where and from what an episode ran.
struct Provenance {
  std::string commit;          // git commit of the harness (hex; "-dirty" suffix allowed)
  std::string host;            // host name
  std::string cpu;             // CPU model string
  std::string start_time_utc;  // ISO 8601, e.g. "2025-01-31T12:00:00Z"
  std::string tts_version;     // the harness's version, e.g. "0.1.0"
};

struct ResultRecord {
  int schema_version = kResultSchemaVersion;
  std::string scenario;     // e.g. "dsb_perturbed"
  std::string family;       // "dsb" | "ss" | "dpp"
  std::string setting;      // "seen" | "unseen" | "perturbed" | "human"
  std::string controller;   // registry name, e.g. "tts", "expert"
  bool privileged = false;  // the controller read ground truth (ControllerSpecs)
  std::uint64_t seed = 0;
  int episode_index = 0;
  std::string config_hash;  // hex digest of resolved_config
  // The scenario + controller config as it was applied, every default filled in. Opaque here;
  // key order is kept as given.
  nlohmann::ordered_json resolved_config = nlohmann::ordered_json::object();
  bool success = false;
  std::string outcome;         // "success" | "time_limit" | "declared_failure" | "error"
  std::string failure_reason;  // empty on success, e.g. "time limit: goal (a, on, b) never held"
  int subgoals_reached = 0;
  int subgoals_total = 0;
  double sim_time_s = 0.0;                        // simulated time of the episode
  double wall_time_s = 0.0;                       // wall-clock time it took
  std::string error;                              // empty unless outcome == "error"
  std::vector<PerturbationRecord> perturbations;  // every perturbation of the scenario
  Provenance provenance;

  // Every perturbation of the scenario happened in full (true without perturbations).
  bool FullyPerturbed() const;
};

bool operator==(const Provenance& a, const Provenance& b);
bool operator==(const ResultRecord& a, const ResultRecord& b);
inline bool operator!=(const ResultRecord& a, const ResultRecord& b) { return !(a == b); }

// Throws std::invalid_argument naming the first field that breaks the schema: an unknown
// family/setting/outcome, success != (outcome == "success"), a failure_reason on success, an
// error text without outcome "error", config_hash not hex, subgoals_reached outside
// [0, subgoals_total], negative or non-finite times, empty scenario/controller.
void ValidateResult(const ResultRecord& record);

// Pretty-printed JSON (2-space indent, trailing newline), keys in the order above. Throws
// std::invalid_argument if the record is invalid (see ValidateResult).
std::string ToJson(const ResultRecord& record);

// Parses and validates a record. `source` names the text in errors (a path, or "<string>").
// Throws std::runtime_error "<source>: key '<key>': <what was expected and what came>", or
// "<source>: not valid JSON ..." for text that does not parse (e.g. a truncated file).
ResultRecord ResultFromJson(const std::string& text, const std::string& source);

// Reads and parses one file. Throws std::runtime_error naming the path.
ResultRecord LoadResult(const std::string& path);

// What a result's temporary file adds to its path, before the writer's pid.
inline constexpr char kResultTemporaryInfix[] = ".tmp.";

// Writes to `path + ".tmp.<pid>"`, fsyncs, then renames onto `path`, so a reader (or a writer
// killed midway) never leaves a half-written result at `path`. Creates missing parent
// directories. Throws std::invalid_argument for an invalid record and std::runtime_error
// (naming the path) for I/O errors, removing the temporary file.
void SaveResultAtomically(const ResultRecord& record, const std::string& path);

// What LoadResultsDir saw.
struct LoadStats {
  int files_found = 0;    // *.json files under the directory
  int files_skipped = 0;  // did not parse or validate
  int duplicates = 0;     // same (scenario, controller, seed) as a record read before
};

// Every `*.json` result under `dir`, recursively, read in sorted path order. Files that do not
// parse or validate are skipped with a warning naming the file and the problem. Records with
// the same (scenario, controller, seed) as one read earlier are dropped with a warning (the
// first in path order is kept; the warning says if the config hashes differ). `warnings` and
// `stats` may be null. Throws std::runtime_error if `dir` is not a directory.
std::vector<ResultRecord> LoadResultsDir(const std::string& dir, std::vector<std::string>* warnings,
                                         LoadStats* stats = nullptr);

}  // namespace tts::metrics
