#include "metrics/table2.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <numeric>

#include "metrics/wilson.h"

#include <nlohmann/json.hpp>
#include <stdexcept>

namespace tts::metrics {

namespace {

std::string Rate(int k, int n) {
  if (n == 0) return "—";
  const Interval ci = Wilson(k, n);
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.1f%% (%d/%d) [%.1f–%.1f]", 100.0 * k / n, k, n, 100 * ci.low, 100 * ci.high);
  return buf;
}

double Median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}
double Mean(const std::vector<double>& v) {
  return v.empty() ? 0 : std::accumulate(v.begin(), v.end(), 0.0) / v.size();
}

}  // namespace

void WriteTable2Markdown(const std::vector<Table2Row>& rows, const std::vector<std::string>& header, std::ostream& out,
                         const std::vector<std::string>& relation_names) {
  for (const auto& h : header) out << h << "\n";
  if (!header.empty()) out << "\n";
  out << "| mode | family | rollouts | relation accuracy | change recall | change recall, new relation held >= 1 check "
         "| change precision | delay mean / median "
         "(s) | verifier calls / rollout | compute / check (ms) | compute / rollout (s) | rollout time modelled (s) "
         "|\n";
  out << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : rows) {
    char delay[64], calls[32], ms[32], roll[32], modelled[32];
    std::snprintf(modelled, sizeof modelled, "%.1f", r.modelled_s_per_rollout);
    std::snprintf(delay, sizeof delay, "%.2f / %.2f", Mean(r.changes.delays_s), Median(r.changes.delays_s));
    std::snprintf(calls, sizeof calls, "%.1f", r.rollouts ? static_cast<double>(r.verifier_calls) / r.rollouts : 0.0);
    std::snprintf(ms, sizeof ms, "%.2f", r.compute_ms_per_check);
    std::snprintf(roll, sizeof roll, "%.3f", r.compute_ms_per_check * r.checks_per_rollout / 1000.0);
    out << "| " << r.mode << " | " << r.family << " | " << r.rollouts << " | " << Rate(r.pair_correct, r.pair_checks)
        << " | " << Rate(r.changes.detected, r.changes.true_changes) << " | "
        << (r.persistent_true_changes < 0 ? std::string("—") : Rate(r.persistent_detected, r.persistent_true_changes))
        << " | " << Rate(r.changes.matched_flags, r.changes.flags) << " | " << delay << " | " << calls << " | " << ms
        << " | " << roll << " | " << modelled << " |\n";
  }
  out << "\nCells: rate (k/n) [95% Wilson interval]. Relation accuracy is over (check, pair) entries whose "
         "two instances were perceived.\n";
  // Which true changes were missed, by (subject kind, new relation): where recall is lost.
  for (const auto& r : rows) {
    if (r.family != "all") continue;
    std::map<std::string, int> by;
    for (const auto& e : r.changes.missed) {
      const std::string subject =
          e.subject == "gripper" ? "gripper" : (e.subject == "left_pan" ? "left_pan" : "object");
      by[subject + " -> " +
         (e.to >= 0 && e.to < static_cast<int>(relation_names.size()) ? relation_names[e.to] : "?")]++;
    }
    std::vector<std::pair<int, std::string>> sorted;
    for (const auto& [k, v] : by) sorted.push_back({-v, k});
    std::sort(sorted.begin(), sorted.end());
    std::vector<std::pair<int, std::string>> conf;
    for (const auto& [k, v] : r.confusions) conf.push_back({-v, k});
    std::sort(conf.begin(), conf.end());
    out << "\nWrong checks (" << r.mode << ", all families), true -> predicted:";
    for (const auto& [v, k] : conf) out << " " << k << " " << -v << ";";
    out << "\nMissed changes (" << r.mode << ", all families), by subject and new relation:";
    for (const auto& [v, k] : sorted) out << " " << k << " " << -v << ";";
    out << "\n";
  }
}

void WriteTable2Csv(const std::vector<Table2Row>& rows, std::ostream& out) {
  out << "mode,family,rollouts,pair_checks,pair_correct,accuracy,accuracy_low,accuracy_high,unperceived_checks,"
         "true_changes,detected,recall,recall_low,recall_high,flags,matched_flags,precision,precision_low,"
         "precision_high,delay_mean_s,delay_median_s,verifier_calls,compute_ms_per_check,checks_per_rollout,modelled_s_"
         "per_rollout\n";
  for (const auto& r : rows) {
    auto rate = [&](int k, int n) {
      const Interval ci = Wilson(k, n);
      char buf[96];
      std::snprintf(buf, sizeof buf, "%.6f,%.6f,%.6f", n ? static_cast<double>(k) / n : 0.0, ci.low, ci.high);
      return std::string(buf);
    };
    out << r.mode << "," << r.family << "," << r.rollouts << "," << r.pair_checks << "," << r.pair_correct << ","
        << rate(r.pair_correct, r.pair_checks) << "," << r.unperceived_checks << "," << r.changes.true_changes << ","
        << r.changes.detected << "," << rate(r.changes.detected, r.changes.true_changes) << "," << r.changes.flags
        << "," << r.changes.matched_flags << "," << rate(r.changes.matched_flags, r.changes.flags) << ","
        << Mean(r.changes.delays_s) << "," << Median(r.changes.delays_s) << "," << r.verifier_calls << ","
        << r.compute_ms_per_check << "," << r.checks_per_rollout << "," << r.modelled_s_per_rollout << ","
        << r.persistent_true_changes << "," << r.persistent_detected << "\n";
  }
}

std::string Table2ToJson(const std::vector<Table2Row>& rows, const std::vector<std::string>& header) {
  nlohmann::json j;
  j["header"] = header;
  j["rows"] = nlohmann::json::array();
  for (const auto& r : rows) {
    nlohmann::json missed = nlohmann::json::array();
    for (const auto& e : r.changes.missed)
      missed.push_back({{"subject", e.subject}, {"object", e.object}, {"to", e.to}, {"t_s", e.t_s}});
    j["rows"].push_back({{"mode", r.mode},
                         {"family", r.family},
                         {"rollouts", r.rollouts},
                         {"pair_checks", r.pair_checks},
                         {"pair_correct", r.pair_correct},
                         {"unperceived_checks", r.unperceived_checks},
                         {"true_changes", r.changes.true_changes},
                         {"detected", r.changes.detected},
                         {"flags", r.changes.flags},
                         {"matched_flags", r.changes.matched_flags},
                         {"delays_s", r.changes.delays_s},
                         {"missed", missed},
                         {"verifier_calls", r.verifier_calls},
                         {"compute_ms_per_check", r.compute_ms_per_check},
                         {"checks_per_rollout", r.checks_per_rollout},
                         {"modelled_s_per_rollout", r.modelled_s_per_rollout},
                         {"persistent_true_changes", r.persistent_true_changes},
                         {"persistent_detected", r.persistent_detected},
                         {"confusions", r.confusions}});
  }
  return j.dump(1);
}

std::vector<Table2Row> Table2FromJson(const std::string& text, const std::string& source,
                                      std::vector<std::string>* header) {
  std::vector<Table2Row> rows;
  std::string key = "(document)";
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    key = "header";
    if (header != nullptr) *header = j.at("header").get<std::vector<std::string>>();
    key = "rows";
    for (const auto& r : j.at("rows")) {
      Table2Row t;
      key = "rows[].mode";
      t.mode = r.at("mode").get<std::string>();
      key = "rows[].family";
      t.family = r.at("family").get<std::string>();
      key = "rows[] counts";
      t.rollouts = r.at("rollouts").get<int>();
      t.pair_checks = r.at("pair_checks").get<int>();
      t.pair_correct = r.at("pair_correct").get<int>();
      t.unperceived_checks = r.at("unperceived_checks").get<int>();
      t.changes.true_changes = r.at("true_changes").get<int>();
      t.changes.detected = r.at("detected").get<int>();
      t.changes.flags = r.at("flags").get<int>();
      t.changes.matched_flags = r.at("matched_flags").get<int>();
      t.changes.delays_s = r.at("delays_s").get<std::vector<double>>();
      key = "rows[].missed";
      for (const auto& e : r.at("missed")) {
        t.changes.missed.push_back({e.at("subject").get<std::string>(), e.at("object").get<std::string>(),
                                    e.at("to").get<int>(), e.at("t_s").get<double>()});
      }
      key = "rows[] figures";
      t.verifier_calls = r.at("verifier_calls").get<int>();
      t.compute_ms_per_check = r.at("compute_ms_per_check").get<double>();
      t.checks_per_rollout = r.at("checks_per_rollout").get<double>();
      t.modelled_s_per_rollout = r.at("modelled_s_per_rollout").get<double>();
      t.persistent_true_changes = r.value("persistent_true_changes", -1);
      t.persistent_detected = r.value("persistent_detected", 0);
      key = "rows[].confusions";
      t.confusions = r.at("confusions").get<std::map<std::string, int>>();
      rows.push_back(std::move(t));
    }
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(source + ": key " + key + ": not a Table II rows file (" + e.what() + ")");
  }
  return rows;
}

}  // namespace tts::metrics
