#include "harness/eval/sweep_compare.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "metrics/two_proportions.h"

namespace tts::eval {
namespace {

using nlohmann::ordered_json;

struct CellCounts {
  int n = 0, successes = 0, missing = 0;
  double rtf = 0, compute = 0, task_s = 0;
  double low = 0, high = 1;
};

// The cells of a merged document by (label, setting), checked as they are read.
std::map<std::pair<std::string, std::string>, CellCounts> Cells(const ordered_json& m, const std::string& source) {
  if (!m.is_object() || !m.contains("cells") || !m["cells"].is_array())
    throw std::runtime_error(source + ": key 'cells': expected the list of a merged sweep (merged.json)");
  std::map<std::pair<std::string, std::string>, CellCounts> out;
  for (size_t i = 0; i < m["cells"].size(); ++i) {
    const ordered_json& c = m["cells"][i];
    const std::string where = source + ": key 'cells[" + std::to_string(i) + "]'";
    try {
      CellCounts k;
      k.n = c.at("n").get<int>();
      k.successes = c.at("successes").get<int>();
      k.missing = static_cast<int>(c.at("missing").size());
      k.rtf = c.at("speed").at("median_real_time_factor").get<double>();
      k.compute = c.at("speed").at("modelled_compute_per_sim_s").get<double>();
      k.task_s = c.at("median_success_sim_time_s").get<double>();
      k.low = c.at("wilson_low").get<double>();
      k.high = c.at("wilson_high").get<double>();
      if (k.n < 0 || k.successes < 0 || k.successes > k.n) throw std::runtime_error("successes outside [0, n]");
      out[{c.at("label").get<std::string>(), c.at("setting").get<std::string>()}] = k;
    } catch (const std::exception& e) {
      throw std::runtime_error(where + ": " + e.what());
    }
  }
  return out;
}

std::string Pct(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.0f%%", 100 * v);
  return b;
}
std::string Num(double v, int digits) {
  char b[32];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}

ordered_json ReadMerged(const std::string& dir) {
  const std::string path = dir + "/merged.json";
  std::ifstream f(path);
  if (!f) throw std::runtime_error(path + ": cannot open the file (is " + dir + " a merged sweep?)");
  try {
    return ordered_json::parse(f);
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": not valid JSON: " + e.what());
  }
}

}  // namespace

Comparison CompareSweeps(const ordered_json& tonight, const ordered_json& baseline, const CompareOptions& options) {
  const auto now = Cells(tonight, "tonight");
  const auto base = Cells(baseline, "baseline");
  struct Row {
    std::string label, setting;
    CellCounts a, b;
    bool both = false;
    double p = 1.0, p_holm = 1.0;
  };
  std::vector<Row> rows;
  std::vector<double> ps;
  for (const auto& [key, a] : now) {
    Row r{key.first, key.second, a, {}, false};
    const auto it = base.find(key);
    if (it != base.end() && a.n > 0 && it->second.n > 0) {
      r.b = it->second;
      r.both = true;
      r.p = metrics::FisherLowerP(a.successes, a.n, r.b.successes, r.b.n);
      ps.push_back(r.p);
    }
    rows.push_back(r);
  }
  const std::vector<double> adjusted = metrics::HolmAdjust(ps);
  size_t next = 0;
  for (Row& r : rows)
    if (r.both) r.p_holm = adjusted[next++];

  Comparison out;
  int drops = 0, slow = 0, missing = 0;
  ordered_json cells = ordered_json::array();
  std::ostringstream md, csv;
  md << "# Sweep comparison: tonight vs baseline\n\n";
  md << "Per cell: success rate (successes/n) [95% Wilson], difference, one-sided Fisher's exact p of a drop and "
        "its Holm-adjusted value across the "
     << ps.size() << " compared cells; **DROP** where the adjusted p < " << options.alpha
     << ". Speed: median real-time factor, modelled compute per simulated second and median simulated time to "
        "success, **SLOWER** when worse by more "
        "than "
     << Pct(options.speed_tolerance) << ".\n\n";
  md << "| controller | setting | tonight | baseline | difference | p | p (Holm) | speed (tonight / baseline) | "
        "flags |\n|---|---|---|---|---|---|---|---|---|\n";
  csv << "controller,setting,tonight_successes,tonight_n,tonight_rate,baseline_successes,baseline_n,baseline_rate,"
         "difference,p,p_holm,drop,tonight_rtf,baseline_rtf,tonight_compute_per_sim_s,baseline_compute_per_sim_s,"
         "tonight_success_sim_s,baseline_success_sim_s,slower,tonight_missing\n";
  for (const Row& r : rows) {
    const double ra = r.a.n ? static_cast<double>(r.a.successes) / r.a.n : 0.0;
    const double rb = r.b.n ? static_cast<double>(r.b.successes) / r.b.n : 0.0;
    const bool drop = r.both && ra < rb && r.p_holm < options.alpha;
    const double k = 1.0 + options.speed_tolerance;
    const bool slower_rtf = r.both && r.b.rtf > 0 && r.a.rtf > 0 && r.a.rtf * k < r.b.rtf;
    const bool slower_compute =
        r.both && r.a.compute > k * r.b.compute && r.a.compute - r.b.compute > 1e-3;  // ignore 0 vs tiny
    // The task itself taking longer in simulated time (deterministic given the seeds).
    const bool slower_task = r.both && r.b.task_s > 0 && r.a.task_s > k * r.b.task_s;
    const bool slower = slower_rtf || slower_compute || slower_task;
    drops += drop;
    slow += slower;
    missing += r.a.missing;
    std::string flags;
    if (drop) flags += "**DROP** ";
    if (slower)
      flags += std::string("**SLOWER**") + (slower_rtf ? " (real-time factor)" : "") +
               (slower_compute ? " (compute)" : "") + (slower_task ? " (time to success)" : "") + " ";
    if (r.a.missing) flags += std::to_string(r.a.missing) + " missing tonight ";
    if (!r.both) flags += "not in the baseline ";
    md << "| " << r.label << " | " << r.setting << " | " << Pct(ra) << " (" << r.a.successes << "/" << r.a.n << ") ["
       << Pct(r.a.low) << ", " << Pct(r.a.high) << "] | ";
    if (r.both)
      md << Pct(rb) << " (" << r.b.successes << "/" << r.b.n << ") [" << Pct(r.b.low) << ", " << Pct(r.b.high) << "] | "
         << (ra >= rb ? "+" : "") << Num(100 * (ra - rb), 3) << " pt | " << Num(r.p, 3) << " | " << Num(r.p_holm, 3)
         << " | RTF " << Num(r.a.rtf, 3) << " / " << Num(r.b.rtf, 3) << ", to success " << Num(r.a.task_s, 3) << " / "
         << Num(r.b.task_s, 3) << " s";
    else
      md << "- | - | - | - | -";
    md << " | " << flags << "|\n";
    csv << r.label << "," << r.setting << "," << r.a.successes << "," << r.a.n << "," << ra << "," << r.b.successes
        << "," << r.b.n << "," << rb << "," << (ra - rb) << "," << r.p << "," << r.p_holm << "," << drop << ","
        << r.a.rtf << "," << r.b.rtf << "," << r.a.compute << "," << r.b.compute << "," << r.a.task_s << ","
        << r.b.task_s << "," << slower << "," << r.a.missing << "\n";
    cells.push_back({{"label", r.label},
                     {"setting", r.setting},
                     {"compared", r.both},
                     {"tonight_rate", ra},
                     {"tonight_n", r.a.n},
                     {"baseline_rate", rb},
                     {"baseline_n", r.b.n},
                     {"difference", ra - rb},
                     {"p", r.p},
                     {"p_holm", r.p_holm},
                     {"drop", drop},
                     {"slower", slower},
                     {"missing", r.a.missing}});
  }
  for (const auto& [key, b] : base)
    if (!now.count(key)) md << "\nCell " << key.first << " / " << key.second << " is in the baseline only.\n";
  auto prov = [](const ordered_json& m) {
    if (!m.contains("provenance")) return std::string("unknown");
    const ordered_json& p = m["provenance"];
    return p.value("commit", "?") + " on " + p.value("host", "?") + " at " + p.value("time_utc", "?");
  };
  md << "\nTonight: " << prov(tonight) << "; baseline: " << prov(baseline) << ".\n";
  if (tonight.contains("provenance") && baseline.contains("provenance") &&
      tonight["provenance"].value("cpu", "") != baseline["provenance"].value("cpu", ""))
    md << "The two ran on different CPUs: read the real-time factors with care.\n";
  md << "\n**" << drops << " significant drop(s), " << slow << " speed regression(s), " << missing
     << " missing episode(s) tonight.**\n";
  out.exit_code = drops + slow > 0 ? kCompareRegression : (missing > 0 ? kCompareIncomplete : kCompareOk);
  out.json = {{"alpha", options.alpha},
              {"test", "one-sided Fisher's exact test, Holm-corrected across cells"},
              {"speed_tolerance", options.speed_tolerance},
              {"drops", drops},
              {"speed_regressions", slow},
              {"missing_tonight", missing},
              {"exit_code", out.exit_code},
              {"cells", cells}};
  out.markdown = md.str();
  out.csv = csv.str();
  return out;
}

Comparison CompareSweepDirs(const std::string& tonight_dir, const std::string& baseline_dir,
                            const CompareOptions& options) {
  return CompareSweeps(ReadMerged(tonight_dir), ReadMerged(baseline_dir), options);
}

}  // namespace tts::eval
