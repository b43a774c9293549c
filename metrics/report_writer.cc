#include "metrics/report_writer.h"

#include <stdexcept>

#include "metrics/csv_writer.h"
#include "metrics/json_writer.h"
#include "metrics/markdown_writer.h"

namespace tts::metrics {

std::unique_ptr<TableWriter> MakeTableWriter(const std::string& format) {
  if (format == "markdown" || format == "md") return std::make_unique<MarkdownWriter>();
  if (format == "csv") return std::make_unique<CsvWriter>();
  if (format == "json") return std::make_unique<JsonWriter>();
  throw std::invalid_argument("unknown table format \"" + format + "\": expected markdown (md), csv or json");
}

}  // namespace tts::metrics
