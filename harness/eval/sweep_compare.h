#pragma once
// Tonight's sweep against a baseline (two merged.json of sweep_runner.h): per cell the two
// success rates with n and 95% Wilson intervals, the difference, and a one-sided Fisher's
// exact test of "tonight is lower", Holm-corrected across the cells that both have; only a
// significant drop is flagged. Speed is compared per cell from the records and traces: the
// median real-time factor (simulated over wall time; machine-dependent, so only meaningful
// on the same kind of machine) and the controller's modelled compute per simulated second
// (from the traces' compute events), each flagged when worse by more than a tolerance.

#include <string>

#include <nlohmann/json.hpp>

namespace tts::eval {

struct CompareOptions {
  double alpha = 0.05;            // family-wise, across the cells
  double speed_tolerance = 0.25;  // flagged when 25% slower
};

// Exit codes of tts sweep compare (a cron job acts on them).
inline constexpr int kCompareOk = 0;
inline constexpr int kCompareRegression = 3;  // a significant drop or a speed regression
inline constexpr int kCompareIncomplete = 4;  // no regression, but tonight has missing episodes

struct Comparison {
  nlohmann::ordered_json json;
  std::string markdown;
  std::string csv;
  int exit_code = kCompareOk;
};

// Throws std::runtime_error naming the file and key for a merged.json that is not one.
Comparison CompareSweeps(const nlohmann::ordered_json& tonight, const nlohmann::ordered_json& baseline,
                         const CompareOptions& options);
Comparison CompareSweepDirs(const std::string& tonight_dir, const std::string& baseline_dir,
                            const CompareOptions& options);

}  // namespace tts::eval
