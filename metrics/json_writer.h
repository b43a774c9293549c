#pragma once
// Table I as one JSON document (2-space indent), for plots and other tools:
//
//   { "table": "I", "result_files_read": N, "records_used": N, "notes": [...],
//     "warnings": [...],
//     "columns": [{"id", "family", "setting", "label"}, ...],
//     "rows": [{"controller", "label", "privileged",
//               "cells": [{"column": id, "successes", "n", "errors",
//                          "rate", "ci_low", "ci_high"}, ...],   // rate/ci null when n = 0
//               "average", "average_columns",                     // average null if none
//               "failed_episodes",
//               "failures": [{"outcome", "reason", "count",
//                             "examples": [{"scenario", "seed", "episode_index"}]}]}] }
//
// Rates are fractions in [0, 1].

#include <ostream>

#include "metrics/report_writer.h"

namespace tts::metrics {

class JsonWriter final : public TableWriter {
 public:
  void Write(const Table1& table, std::ostream& out) override;
};

}  // namespace tts::metrics
