#pragma once
// One small interface for the output formats of Table I, one class per format (as Google
// Benchmark's BenchmarkReporter): markdown_writer.h, csv_writer.h, json_writer.h.

#include <memory>
#include <ostream>
#include <string>

#include "metrics/table1.h"

namespace tts::metrics {

class TableWriter {
 public:
  virtual ~TableWriter() = default;
  // Writes the whole table to `out`.
  virtual void Write(const Table1& table, std::ostream& out) = 0;
};

// The writer for "markdown" (or "md"), "csv" or "json". Throws std::invalid_argument for any
// other name, listing these.
std::unique_ptr<TableWriter> MakeTableWriter(const std::string& format);

}  // namespace tts::metrics
