#include "metrics/csv_writer.h"

#include <charconv>
#include <string>

namespace tts::metrics {
namespace {

std::string Field(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

// Shortest text that parses back to exactly `value`.
std::string Number(double value) {
  char buf[32];
  const auto result = std::to_chars(buf, buf + sizeof buf, value);
  return std::string(buf, result.ptr);
}

}  // namespace

void CsvWriter::Write(const Table1& table, std::ostream& out) {
  out << "controller,column,successes,n,rate,ci_low,ci_high,privileged,perturbed,fully_perturbed\n";
  for (const Table1Row& row : table.rows) {
    const std::string name = Field(row.controller);
    const char* privileged = row.privileged ? "true" : "false";
    for (std::size_t i = 0; i < row.cells.size(); ++i) {
      const Table1Cell& cell = row.cells[i];
      out << name << ',' << Field(table.columns[i].label) << ',' << cell.successes << ',' << cell.n << ',';
      if (cell.empty())
        out << ",,";
      else
        out << Number(cell.rate) << ',' << Number(cell.ci.low) << ',' << Number(cell.ci.high);
      out << ',' << privileged << ',' << cell.perturbed << ',' << cell.fully_perturbed << '\n';
    }
    out << name << ",Average,,," << (row.average ? Number(*row.average) : "") << ",,," << privileged << ",,\n";
  }
}

}  // namespace tts::metrics
