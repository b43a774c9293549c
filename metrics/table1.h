#pragma once
// The paper's Table I (success rate per controller and task setting) built from result
// records, plus, per controller, a summary of why its failed episodes failed.
//
// Layout: one row per controller; the columns, in the paper's order, are DSB Seen,
// DSB Perturbed, SS Seen, SS Unseen, DPP Seen, DPP Unseen, DPP Perturbed, then Average. A
// record belongs to the column of its (family, setting); records of other combinations
// (e.g. ss/perturbed) are in no column and are counted in Table1::warnings.
//
// Counting: n is every episode of the cell, including those that ended in outcome "error"
// (a crash is a failed attempt, as in OMPL's Benchmark; the failure summary lists them apart).
// An episode whose scenario has perturbations counts as a success only if every perturbation
// happened in full (ResultRecord::FullyPerturbed): a success on an episode that was not fully
// perturbed is not a perturbed success; it is counted apart (unperturbed_successes) and listed
// in the failure summary under outcome "success_not_fully_perturbed".
//
// Failure summary: failed episodes are grouped by (outcome, failure_reason with its numbers
// replaced by '#', see NormalizeFailureReason). Numbers inside identifiers (block_3) are kept,
// so "goal (red_block, on, table) never held" and "goal (blue_block, on, red_block) never
// held" stay apart, while "physics blow-up at t = 3.2 s" and "... at t = 7.9 s" merge.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "metrics/result_record.h"
#include "metrics/wilson.h"

namespace tts::metrics {

struct Table1Column {
  std::string id;       // "dsb_seen"
  std::string family;   // "dsb"
  std::string setting;  // "seen"
  std::string label;    // "DSB Seen"
};

// The seven columns of Table I in the paper's order (Average is not among them).
const std::vector<Table1Column>& Table1Columns();

struct Table1Cell {
  int successes = 0;
  int n = 0;                      // episodes; 0 = empty cell, shown as "—"
  int errors = 0;                 // of n, episodes with outcome "error"
  int perturbed = 0;              // of n, episodes whose scenario has perturbations
  int fully_perturbed = 0;        // of those, episodes in which every perturbation happened in full
  int unperturbed_successes = 0;  // successes of episodes not fully perturbed (not in successes)
  double rate = 0.0;              // successes / n; 0 for an empty cell
  Interval ci{0.0, 1.0};          // 95% Wilson interval
  bool empty() const { return n == 0; }
};

// One episode, enough to find it again.
struct EpisodeRef {
  std::string scenario;
  std::uint64_t seed = 0;
  int episode_index = 0;
};

struct FailureGroup {
  std::string outcome;  // "time_limit" | "declared_failure" | "error"
  std::string reason;   // NormalizeFailureReason(failure_reason); "" if none was given
  int count = 0;
  std::vector<EpisodeRef> examples;  // up to 3, smallest (scenario, seed) first
};

struct Table1Row {
  std::string controller;
  bool privileged = false;        // any of its records is privileged
  std::string label;              // controller, plus " (privileged)" if privileged
  std::vector<Table1Cell> cells;  // one per Table1Columns(), same order
  // Unweighted mean of the rates of the non-empty cells; nullopt if all are empty.
  std::optional<double> average;
  int average_columns = 0;  // number of non-empty cells the average is over
  int failed_episodes = 0;
  std::vector<FailureGroup> failures;  // most frequent first, then by outcome and reason
};

struct Table1Inputs {
  // Rows in this order first; controllers not listed follow by name, non-privileged before
  // privileged (the privileged expert is a reference, not a contender). A listed controller
  // without records still gets a row of empty cells.
  std::vector<std::string> controller_order;
  // Stand-ins used and other free-text notes, printed with the table.
  std::vector<std::string> notes;
  // Result files read to get the records (e.g. LoadStats::files_found); -1 = not known,
  // reported as the number of records.
  int result_files_read = -1;
  double z = kZ95;
};

struct Table1 {
  std::vector<Table1Column> columns;  // Table1Columns()
  std::vector<Table1Row> rows;
  int records_used = 0;       // records that fell in a column
  int result_files_read = 0;  // from Table1Inputs, or the number of records given
  std::vector<std::string> notes;
  std::vector<std::string> warnings;  // records in no column, mixed privileged flags
};

Table1 BuildTable1(const std::vector<ResultRecord>& records, const Table1Inputs& inputs = {});

// The failure-grouping key of a reason: each number that does not continue an identifier
// (decimal, signed, with exponent) becomes '#', and runs of whitespace become one space.
// "error: physics blow-up: body 3 speed 1.5e+03 m/s" -> "error: physics blow-up: body # speed
// # m/s"; "block_3" and "(a, on, b)" are unchanged.
std::string NormalizeFailureReason(const std::string& reason);

}  // namespace tts::metrics
