#include "metrics/table1.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <set>
#include <tuple>
#include <utility>

namespace tts::metrics {
namespace {

constexpr std::size_t kMaxExamples = 3;

bool IsDigit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }
bool IsWordChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_'; }
bool IsSpace(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

int ColumnIndex(const std::string& family, const std::string& setting) {
  const auto& columns = Table1Columns();
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i].family == family && columns[i].setting == setting) return static_cast<int>(i);
  return -1;
}

struct RowBuilder {
  bool privileged = false;
  bool any_unprivileged = false;
  std::vector<Table1Cell> cells = std::vector<Table1Cell>(Table1Columns().size());
  // (outcome, reason) -> count and every failed episode of the group.
  std::map<std::pair<std::string, std::string>, std::vector<EpisodeRef>> failures;
};

bool RefLess(const EpisodeRef& a, const EpisodeRef& b) {
  return std::tie(a.scenario, a.seed, a.episode_index) < std::tie(b.scenario, b.seed, b.episode_index);
}

}  // namespace

const std::vector<Table1Column>& Table1Columns() {
  static const std::vector<Table1Column> kColumns = {
      {"dsb_seen", "dsb", "seen", "DSB Seen"},
      {"dsb_perturbed", "dsb", "perturbed", "DSB Perturbed"},
      {"ss_seen", "ss", "seen", "SS Seen"},
      {"ss_unseen", "ss", "unseen", "SS Unseen"},
      {"dpp_seen", "dpp", "seen", "DPP Seen"},
      {"dpp_unseen", "dpp", "unseen", "DPP Unseen"},
      {"dpp_perturbed", "dpp", "perturbed", "DPP Perturbed"},
  };
  return kColumns;
}

std::string NormalizeFailureReason(const std::string& reason) {
  std::string out;
  const std::size_t n = reason.size();
  std::size_t i = 0;
  while (i < n) {
    const char c = reason[i];
    if (IsSpace(c)) {
      while (i < n && IsSpace(reason[i])) ++i;
      out += ' ';
      continue;
    }
    const bool after_word = i > 0 && (IsWordChar(reason[i - 1]) || reason[i - 1] == '.');
    std::size_t j = i;
    if (!after_word && (reason[j] == '-' || reason[j] == '+') && j + 1 < n &&
        (IsDigit(reason[j + 1]) || (reason[j + 1] == '.' && j + 2 < n && IsDigit(reason[j + 2]))))
      ++j;
    const bool starts_number =
        !after_word && (IsDigit(reason[j]) || (reason[j] == '.' && j + 1 < n && IsDigit(reason[j + 1])));
    if (!starts_number) {
      out += c;
      ++i;
      continue;
    }
    while (j < n && IsDigit(reason[j])) ++j;
    if (j + 1 < n && reason[j] == '.' && IsDigit(reason[j + 1])) {
      ++j;
      while (j < n && IsDigit(reason[j])) ++j;
    }
    if (j < n && (reason[j] == 'e' || reason[j] == 'E')) {
      std::size_t k = j + 1;
      if (k < n && (reason[k] == '+' || reason[k] == '-')) ++k;
      if (k < n && IsDigit(reason[k])) {
        while (k < n && IsDigit(reason[k])) ++k;
        j = k;
      }
    }
    out += '#';
    i = j;
  }
  // Trim the spaces the collapsing may have left at the ends.
  const auto first = out.find_first_not_of(' ');
  if (first == std::string::npos) return "";
  return out.substr(first, out.find_last_not_of(' ') - first + 1);
}

Table1 BuildTable1(const std::vector<ResultRecord>& records, const Table1Inputs& inputs) {
  Table1 table;
  table.columns = Table1Columns();
  table.notes = inputs.notes;
  table.result_files_read = inputs.result_files_read >= 0 ? inputs.result_files_read : static_cast<int>(records.size());

  std::map<std::string, RowBuilder> builders;
  std::map<std::pair<std::string, std::string>, int> outside;  // (family, setting) -> count
  for (const ResultRecord& r : records) {
    const int col = ColumnIndex(r.family, r.setting);
    if (col < 0) {
      ++outside[{r.family, r.setting}];
      continue;
    }
    ++table.records_used;
    RowBuilder& b = builders[r.controller];
    (r.privileged ? b.privileged : b.any_unprivileged) = true;
    Table1Cell& cell = b.cells[static_cast<std::size_t>(col)];
    ++cell.n;
    const bool full = r.FullyPerturbed();
    if (!r.perturbations.empty()) {
      ++cell.perturbed;
      cell.fully_perturbed += full;
    }
    if (r.success && full) {
      ++cell.successes;
      continue;
    }
    if (r.success) {
      ++cell.unperturbed_successes;
      std::string reason = "not every perturbation happened in full:";
      for (const PerturbationRecord& p : r.perturbations)
        if (p.realized != "full") reason += " " + p.name + " " + p.realized + ";";
      b.failures[{"success_not_fully_perturbed", NormalizeFailureReason(reason)}].push_back(
          {r.scenario, r.seed, r.episode_index});
      continue;
    }
    if (r.outcome == kOutcomeError) ++cell.errors;
    b.failures[{r.outcome, NormalizeFailureReason(r.failure_reason)}].push_back({r.scenario, r.seed, r.episode_index});
  }
  for (const auto& [key, count] : outside)
    table.warnings.push_back(std::to_string(count) + " record(s) of family \"" + key.first + "\", setting \"" +
                             key.second + "\" are in no Table I column");

  // Row order: the caller's list, then by (privileged, name).
  std::vector<std::string> order;
  std::set<std::string> placed;
  for (const std::string& c : inputs.controller_order)
    if (placed.insert(c).second) order.push_back(c);
  std::vector<std::string> rest;
  for (const auto& [name, b] : builders)
    if (!placed.count(name)) rest.push_back(name);
  std::stable_sort(rest.begin(), rest.end(), [&](const std::string& a, const std::string& b) {
    return builders[a].privileged < builders[b].privileged;
  });
  order.insert(order.end(), rest.begin(), rest.end());

  for (const std::string& name : order) {
    RowBuilder& b = builders[name];
    if (b.privileged && b.any_unprivileged)
      table.warnings.push_back("controller \"" + name +
                               "\" has privileged and non-privileged records; its row is "
                               "marked privileged");
    Table1Row row;
    row.controller = name;
    row.privileged = b.privileged;
    row.label = b.privileged ? name + " (privileged)" : name;
    row.cells = b.cells;
    double sum = 0.0;
    for (Table1Cell& cell : row.cells) {
      cell.ci = Wilson(cell.successes, cell.n, inputs.z);
      if (cell.empty()) continue;
      cell.rate = static_cast<double>(cell.successes) / cell.n;
      sum += cell.rate;
      ++row.average_columns;
      row.failed_episodes += cell.n - cell.successes;
    }
    if (row.average_columns > 0) row.average = sum / row.average_columns;

    for (auto& [key, refs] : b.failures) {
      std::sort(refs.begin(), refs.end(), RefLess);
      FailureGroup g;
      g.outcome = key.first;
      g.reason = key.second;
      g.count = static_cast<int>(refs.size());
      g.examples.assign(refs.begin(), refs.begin() + std::min(refs.size(), kMaxExamples));
      row.failures.push_back(std::move(g));
    }
    // Most frequent first; the map already ordered ties by (outcome, reason).
    std::stable_sort(row.failures.begin(), row.failures.end(),
                     [](const FailureGroup& x, const FailureGroup& y) { return x.count > y.count; });
    table.rows.push_back(std::move(row));
  }
  return table;
}

}  // namespace tts::metrics
