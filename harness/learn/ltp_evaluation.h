#pragma once
// The only_ltp row of Table II on held-out demos (those without @annotated): the LTP checks
// every `check_every` frames (the controller's cadence), each recorded pair's feasible argmax
// is compared with the true relation, and the windowed-argmax flags are matched to the
// dataset's debounced true changes (/transitions; the change is at a segment's frame_end).

#include <map>
#include <string>
#include <vector>

#include "controllers/tts/relation/ltp_model.h"
#include "harness/dataset/dataset_reader.h"
#include "metrics/table2.h"

namespace tts::learn {

struct LtpEvalOptions {
  int check_every = 5;         // frames between checks (5 control steps at 15 Hz)
  int flag_window = 2;         // checks that must agree (relation/change_flag.h)
  double frame_rate_hz = 15;   // of the stored frames (15 Hz control, record_every 1)
  double early_s = 0.5;        // a flag may precede the true change by this much
  double late_s = 1.0;         // and follow it by this much (the "within 1 s")
  int max_demos_per_file = 0;  // 0 = all held-out demos
};

// What running the LTP over one demo at the check cadence gives.
struct DemoRun {
  std::string family;  // the scenario name's prefix
  int checks = 0;
  int pair_checks = 0, pair_correct = 0, unperceived_checks = 0;
  double compute_s = 0;                   // perception + features + LTP
  std::map<std::string, int> confusions;  // wrong checks, "true -> predicted"
  // The windowed-argmax flags as transitions (frame_start = frame_end = the check's frame).
  std::vector<dataset::Transition> flags;
};
DemoRun RunLtpOverDemo(relation::LtpPredictor& ltp, const dataset::DatasetReader& reader, const dataset::DemoInfo& demo,
                       const LtpEvalOptions& options);

// One row per family found (by the scenario name's prefix) and an "all" row.
std::vector<metrics::Table2Row> EvaluateLtp(relation::LtpPredictor& ltp, const std::vector<std::string>& files,
                                            const LtpEvalOptions& options);

}  // namespace tts::learn
