#include "metrics/json_writer.h"

#include <nlohmann/json.hpp>

namespace tts::metrics {

void JsonWriter::Write(const Table1& table, std::ostream& out) {
  using Json = nlohmann::ordered_json;
  Json j;
  j["table"] = "I";
  j["result_files_read"] = table.result_files_read;
  j["records_used"] = table.records_used;
  j["notes"] = table.notes;
  j["warnings"] = table.warnings;
  Json columns = Json::array();
  for (const Table1Column& c : table.columns)
    columns.push_back({{"id", c.id}, {"family", c.family}, {"setting", c.setting}, {"label", c.label}});
  j["columns"] = std::move(columns);

  Json rows = Json::array();
  for (const Table1Row& row : table.rows) {
    Json r;
    r["controller"] = row.controller;
    r["label"] = row.label;
    r["privileged"] = row.privileged;
    Json cells = Json::array();
    for (std::size_t i = 0; i < row.cells.size(); ++i) {
      const Table1Cell& cell = row.cells[i];
      Json c;
      c["column"] = table.columns[i].id;
      c["successes"] = cell.successes;
      c["n"] = cell.n;
      c["errors"] = cell.errors;
      c["perturbed"] = cell.perturbed;
      c["fully_perturbed"] = cell.fully_perturbed;
      c["unperturbed_successes"] = cell.unperturbed_successes;
      c["rate"] = cell.empty() ? Json() : Json(cell.rate);
      c["ci_low"] = cell.empty() ? Json() : Json(cell.ci.low);
      c["ci_high"] = cell.empty() ? Json() : Json(cell.ci.high);
      cells.push_back(std::move(c));
    }
    r["cells"] = std::move(cells);
    r["average"] = row.average ? Json(*row.average) : Json();
    r["average_columns"] = row.average_columns;
    r["failed_episodes"] = row.failed_episodes;
    Json failures = Json::array();
    for (const FailureGroup& g : row.failures) {
      Json examples = Json::array();
      for (const EpisodeRef& e : g.examples)
        examples.push_back({{"scenario", e.scenario}, {"seed", e.seed}, {"episode_index", e.episode_index}});
      failures.push_back(
          {{"outcome", g.outcome}, {"reason", g.reason}, {"count", g.count}, {"examples", std::move(examples)}});
    }
    r["failures"] = std::move(failures);
    rows.push_back(std::move(r));
  }
  j["rows"] = std::move(rows);
  out << j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';
}

}  // namespace tts::metrics
