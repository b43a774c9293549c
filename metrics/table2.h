#pragma once
// The paper's Table II (relation predictor modes) as Markdown and CSV: per mode and family,
// relation accuracy over the checked pairs, change recall / precision with n and 95% Wilson
// intervals, the delay of detected changes, verifier calls and compute time per rollout.

#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "metrics/relation_metrics.h"

namespace tts::metrics {

struct Table2Row {
  std::string mode;     // "only_ltp" | "only_verifier" | "cascade"
  std::string family;   // "dsb" | "ss" | "dpp" | "all"
  int rollouts = 0;     // held-out demos (or episodes)
  int pair_checks = 0;  // checked (pair, check) entries with a true relation
  int pair_correct = 0;
  int unperceived_checks = 0;  // pair checks skipped: an instance of the pair not perceived
  ChangeMatch changes;
  // Recall over the true changes whose new relation then holds for at least one check interval
  // (shorter states, e.g. a pan swinging through `level` for 3 frames, no check can see);
  // -1: not measured (only_ltp's raw-argmax evaluation).
  int persistent_true_changes = -1, persistent_detected = 0;
  int verifier_calls = 0;
  double compute_ms_per_check = 0;  // measured, one core
  double checks_per_rollout = 0;
  // Sim time the verifier's calls are modelled to take per rollout (calls x modelled_call_s).
  double modelled_s_per_rollout = 0;
  // Wrong pair checks by "true -> predicted" relation name.
  std::map<std::string, int> confusions;
};

// Header lines (what, which data, which perception) go before the table; `relation_names`
// (code -> name) names the missed changes listed after it.
void WriteTable2Markdown(const std::vector<Table2Row>& rows, const std::vector<std::string>& header, std::ostream& out,
                         const std::vector<std::string>& relation_names = {});
void WriteTable2Csv(const std::vector<Table2Row>& rows, std::ostream& out);

// The rows and header lines as JSON (what `tts relation eval` stores and `tts report` reads back
// to write table2.md / table2.csv). FromJson throws std::runtime_error naming `source` and the key.
std::string Table2ToJson(const std::vector<Table2Row>& rows, const std::vector<std::string>& header);
std::vector<Table2Row> Table2FromJson(const std::string& json, const std::string& source,
                                      std::vector<std::string>* header);

}  // namespace tts::metrics
