#include "metrics/markdown_writer.h"

#include <cstdio>

namespace tts::metrics {
namespace {

std::string Percent(double fraction) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", 100.0 * fraction);
  return buf;
}

// Text safe inside a Markdown table cell.
std::string Escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '|')
      out += "\\|";
    else if (c == '\n' || c == '\r')
      out += ' ';
    else
      out += c;
  }
  return out;
}

std::string Examples(const FailureGroup& g) {
  std::string out;
  for (const EpisodeRef& e : g.examples) {
    if (!out.empty()) out += ", ";
    out += Escape(e.scenario) + " seed " + std::to_string(e.seed);
  }
  return out;
}

}  // namespace

std::string MarkdownCell(const Table1Cell& cell) {
  if (cell.empty()) return "—";
  return Percent(cell.rate) + "% (" + std::to_string(cell.successes) + "/" + std::to_string(cell.n) + ") [" +
         Percent(cell.ci.low) + "–" + Percent(cell.ci.high) + "]";
}

void MarkdownWriter::Write(const Table1& table, std::ostream& out) {
  const std::size_t num_columns = table.columns.size();
  out << "## Table I: success rate\n\n| Controller |";
  for (const Table1Column& c : table.columns) out << ' ' << c.label << " |";
  out << " Average |\n|:---|";
  for (std::size_t i = 0; i <= num_columns; ++i) out << "---:|";
  out << '\n';
  for (const Table1Row& row : table.rows) {
    out << "| " << Escape(row.label) << " |";
    for (const Table1Cell& cell : row.cells) out << ' ' << MarkdownCell(cell) << " |";
    if (!row.average) {
      out << " — |\n";
      continue;
    }
    out << ' ' << Percent(*row.average) << '%';
    if (static_cast<std::size_t>(row.average_columns) < num_columns)
      out << " (" << row.average_columns << '/' << num_columns << " columns)";
    out << " |\n";
  }
  out << "\nCells: success rate (successes/episodes) [95% Wilson interval, %]; — = no "
         "episodes. Average: unweighted mean of the non-empty cells. Episodes that ended in an "
         "error count as failed. Privileged controllers read simulator ground truth.\n\n";
  out << "Result files read: " << table.result_files_read << "; episodes in the table: " << table.records_used << ".\n";

  // Perturbed cells: how many episodes really were perturbed in full.
  std::vector<std::string> perturbed;
  for (const Table1Row& row : table.rows)
    for (std::size_t i = 0; i < row.cells.size(); ++i) {
      const Table1Cell& c = row.cells[i];
      if (c.perturbed == 0) continue;
      std::string line = Escape(row.label) + ", " + table.columns[i].label + ": " + std::to_string(c.fully_perturbed) +
                         "/" + std::to_string(c.perturbed) + " episodes perturbed in full";
      if (c.unperturbed_successes > 0)
        line += "; " + std::to_string(c.unperturbed_successes) +
                " success(es) on episodes not fully perturbed, counted as failures";
      perturbed.push_back(line);
    }
  if (!perturbed.empty()) {
    out << "\n**Perturbations** (a success counts only if every perturbation of its episode happened in full)\n\n";
    for (const std::string& p : perturbed) out << "- " << p << '\n';
  }

  if (!table.notes.empty()) {
    out << "\n**Stand-ins and notes**\n\n";
    for (const std::string& n : table.notes) out << "- " << n << '\n';
  }
  if (!table.warnings.empty()) {
    out << "\n**Warnings**\n\n";
    for (const std::string& w : table.warnings) out << "- " << w << '\n';
  }

  out << "\n### Failures by reason\n";
  for (const Table1Row& row : table.rows) {
    int episodes = 0;
    for (const Table1Cell& cell : row.cells) episodes += cell.n;
    out << "\n**" << row.label << "**: " << row.failed_episodes << " of " << episodes << " episodes failed";
    if (row.failures.empty()) {
      out << ".\n";
      continue;
    }
    out << ".\n\n| count | outcome | reason | examples |\n|---:|:---|:---|:---|\n";
    for (const FailureGroup& g : row.failures)
      out << "| " << g.count << " | " << g.outcome << " | "
          << (g.reason.empty() ? "(no reason given)" : Escape(g.reason)) << " | " << Examples(g) << " |\n";
  }
}

}  // namespace tts::metrics
