#pragma once
// Table I as CSV (RFC 4180: comma-separated, fields quoted when they hold a comma, a quote or a
// line break), one row per controller × column, the Average column last:
//
//   controller,column,successes,n,rate,ci_low,ci_high,privileged
//   tts,DSB Seen,11,14,0.7857142857142857,0.5241...,0.9242...,false
//
// `controller` is the plain name (privilege is the last field); `column` is the Table I label.
// rate and the interval are fractions in [0, 1], written in the shortest form that reads back
// to the same double. An empty cell has successes and n 0 and rate/ci_low/ci_high empty. The
// Average row has only rate (unweighted mean of the non-empty cells; empty if there are none):
// it is not a proportion of episodes, so it has no counts and no interval.

#include <ostream>

#include "metrics/report_writer.h"

namespace tts::metrics {

class CsvWriter final : public TableWriter {
 public:
  void Write(const Table1& table, std::ostream& out) override;
};

}  // namespace tts::metrics
