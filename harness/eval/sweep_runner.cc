#include "harness/eval/sweep_runner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "common/config/text_hash.h"
#include "controllers/registry.h"
#include "harness/episode/provenance.h"
#include "harness/eval/sweep.h"
#include "metrics/result_record.h"
#include "metrics/wilson.h"
#include "scenarios/scenario_spec.h"

namespace tts::eval {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

struct Planned {
  const SweepController* controller = nullptr;
  std::string scenario;  // its name
  int episode = 0;
  uint64_t seed = 0;
  int shard = 0;
  std::string path;  // of the result
};

std::vector<Planned> Enumerate(const SweepSpec& spec, const std::string& out_dir) {
  std::vector<scenarios::ScenarioSpec> scenarios;
  for (const std::string& s : spec.settings) scenarios.push_back(scenarios::LoadScenario(ScenarioPath(s)));
  std::vector<Planned> out;
  int k = 0;  // the same enumeration as RunSweep's, numbered on across the controllers
  for (const SweepController& c : spec.controllers) {
    for (const scenarios::ScenarioSpec& s : scenarios)
      for (int i = spec.first_episode; i < spec.first_episode + spec.episodes; ++i, ++k) {
        Planned p{&c, s.name, i, s.EpisodeSeed(i), k % spec.shards, ""};
        p.path = ResultPath(ShardDir(out_dir, p.shard) + "/" + c.label, c.controller, s.name, i, p.seed);
        out.push_back(p);
      }
  }
  return out;
}

std::string NowUtc() {
  const std::time_t t = std::time(nullptr);
  char b[32];
  std::strftime(b, sizeof b, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return b;
}

ordered_json ReadJson(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error(path + ": cannot open the file");
  try {
    return ordered_json::parse(f);
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": not valid JSON: " + e.what());
  }
}

void WriteAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp);
    f << text;
    if (!f) throw std::runtime_error(tmp + ": cannot write");
  }
  fs::rename(tmp, path);
}

ordered_json ProvenanceJson(const metrics::Provenance& p) {
  return {{"commit", p.commit},
          {"host", p.host},
          {"cpu", p.cpu},
          {"time_utc", p.start_time_utc},
          {"tts_version", p.tts_version}};
}

double Median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Modelled compute seconds the controller reported in a trace (its "compute" events); -1 if
// there is no trace.
double TraceComputeSeconds(const std::string& result_path) {
  const std::string trace = result_path.substr(0, result_path.size() - 5) + ".trace.jsonl";
  std::ifstream f(trace);
  if (!f) return -1.0;
  double total = 0.0;
  std::string line;
  while (std::getline(f, line)) {
    if (line.find("\"type\":\"compute\"") == std::string::npos) continue;
    const ordered_json j = ordered_json::parse(line, nullptr, false);
    if (j.is_object() && j.contains("seconds") && j["seconds"].is_number()) total += j["seconds"].get<double>();
  }
  return total;
}

std::string Fixed(double v, int digits) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

}  // namespace

std::string ShardDir(const std::string& out_dir, int shard) {
  char b[32];
  std::snprintf(b, sizeof b, "/shards/shard_%04d", shard);
  return out_dir + b;
}

ordered_json PlanSweep(const SweepSpec& spec) {
  ordered_json controllers = ordered_json::array();
  for (const SweepController& c : spec.controllers) {
    try {
      controllers.push_back(
          {{"label", c.label},
           {"controller", c.controller},
           {"config_file", c.config},
           {"overrides", c.overrides},
           {"settings", controllers::MakeConfiguredController(c.controller, {c.config, c.overrides}).settings}});
    } catch (const std::invalid_argument& e) {
      throw config::ConfigError(spec.source + ": controller '" + c.label + "': " + e.what());
    }
  }
  const std::vector<Planned> planned = Enumerate(spec, "");
  std::vector<int> per_shard(static_cast<size_t>(spec.shards), 0);
  for (const Planned& p : planned) ++per_shard[static_cast<size_t>(p.shard)];
  ordered_json cells = ordered_json::array();
  for (const SweepController& c : spec.controllers)
    for (const std::string& s : spec.settings)
      cells.push_back({{"label", c.label}, {"setting", s}, {"episodes", spec.episodes}});
  return {{"sweep", spec.name},
          {"file", spec.source},
          {"hash", config::TextHash(spec.text)},
          {"controllers", controllers},
          {"settings", spec.settings},
          {"cells", cells},
          {"episodes_per_cell", spec.episodes},
          {"first_episode", spec.first_episode},
          {"episodes", planned.size()},
          {"shards", spec.shards},
          {"episodes_per_shard", per_shard}};
}

int RunShard(const SweepSpec& spec, int shard, const std::string& out_dir, int jobs) {
  if (shard < 0 || shard >= spec.shards)
    throw std::invalid_argument("shard " + std::to_string(shard) + ": the sweep has shards 0.." +
                                std::to_string(spec.shards - 1));
  const std::string dir = ShardDir(out_dir, shard);
  fs::create_directories(dir);
  const auto start = std::chrono::steady_clock::now();
  const std::string started = NowUtc();
  int ran = 0, done = 0, crashed = 0, total = 0, offset = 0;
  for (const SweepController& c : spec.controllers) {
    SweepOptions o;
    o.scenarios = spec.settings;
    o.controller = c.controller;
    o.controller_config = c.config;
    o.controller_overrides = c.overrides;
    o.episodes = spec.episodes;
    o.first_episode = spec.first_episode;
    o.jobs = jobs;
    o.out_dir = dir + "/" + c.label;
    o.write_traces = spec.traces;
    o.shard_index = shard;
    o.shard_count = spec.shards;
    o.shard_offset = offset;
    offset += static_cast<int>(spec.settings.size()) * spec.episodes;
    const SweepSummary s = RunSweep(o);
    ran += s.ran;
    done += s.already_done;
    crashed += s.crashed;
    total += s.total;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // Every run of the shard is kept (a resumed shard has several).
  const std::string record = dir + "/shard.json";
  ordered_json j = fs::exists(record)
                       ? ReadJson(record)
                       : ordered_json{{"shard", shard}, {"of", spec.shards}, {"runs", ordered_json::array()}};
  const metrics::Provenance p = episode::CurrentProvenance();
  j["sweep_hash"] = config::TextHash(spec.text);
  j["runs"].push_back({{"host", p.host},
                       {"started_utc", started},
                       {"wall_time_s", wall},
                       {"episodes", total},
                       {"already_done", done},
                       {"ran", ran},
                       {"crashed", crashed},
                       {"slurm_job", std::getenv("SLURM_JOB_ID") ? std::getenv("SLURM_JOB_ID") : ""}});
  WriteAtomically(record, j.dump(2) + "\n");
  return crashed;
}

std::vector<int> IncompleteShards(const SweepSpec& spec, const std::string& out_dir) {
  std::vector<bool> incomplete(static_cast<size_t>(spec.shards), false);
  for (const Planned& p : Enumerate(spec, out_dir))
    if (!fs::exists(p.path)) incomplete[static_cast<size_t>(p.shard)] = true;
  std::vector<int> out;
  for (int i = 0; i < spec.shards; ++i)
    if (incomplete[static_cast<size_t>(i)]) out.push_back(i);
  return out;
}

ordered_json MergeSweep(const SweepSpec& spec, const std::string& out_dir) {
  const ordered_json plan = PlanSweep(spec);
  const std::vector<Planned> planned = Enumerate(spec, out_dir);
  struct Cell {
    int done = 0, successes = 0, errors = 0;
    std::vector<std::string> missing;  // "epNNN seed S (shard I)"
    std::vector<double> rtf, wall, compute_per_sim_s, success_sim_s;
    std::map<std::string, int> failures;  // reason -> count
    std::string controller_name, config_hash;
    bool privileged = false;
    std::string config_hashes;
  };
  std::map<std::pair<std::string, std::string>, Cell> cells;  // (label, setting index as text) -> cell
  std::vector<std::string> scenario_names;                    // per setting
  std::map<std::string, std::string> setting_of;              // scenario name -> setting as given
  for (const std::string& s : spec.settings) {
    const std::string name = scenarios::LoadScenario(ScenarioPath(s)).name;
    scenario_names.push_back(name);
    setting_of[name] = s;
  }
  std::vector<std::string> warnings;
  for (const Planned& p : planned) {
    Cell& cell = cells[{p.controller->label, p.scenario}];
    char id[96];
    std::snprintf(id, sizeof id, "ep%03d seed %llu (shard %d)", p.episode, static_cast<unsigned long long>(p.seed),
                  p.shard);
    if (!fs::exists(p.path)) {
      cell.missing.push_back(id);
      continue;
    }
    metrics::ResultRecord r;
    try {
      r = metrics::LoadResult(p.path);
    } catch (const std::exception& e) {
      warnings.push_back(e.what());
      cell.missing.push_back(std::string(id) + ", unreadable");
      continue;
    }
    ++cell.done;
    cell.successes += r.success;
    cell.errors += r.outcome == metrics::kOutcomeError;
    if (!r.success) ++cell.failures[r.failure_reason];
    cell.controller_name = r.controller;
    cell.privileged = r.privileged;
    if (cell.config_hash.empty()) cell.config_hash = r.config_hash;
    if (r.wall_time_s > 0) {
      cell.rtf.push_back(r.sim_time_s / r.wall_time_s);
      cell.wall.push_back(r.wall_time_s);
    }
    if (r.success) cell.success_sim_s.push_back(r.sim_time_s);
    const double compute = TraceComputeSeconds(p.path);
    if (compute >= 0 && r.sim_time_s > 0) cell.compute_per_sim_s.push_back(compute / r.sim_time_s);
  }

  ordered_json out_cells = ordered_json::array();
  int missing_total = 0, error_total = 0;
  for (const SweepController& c : spec.controllers)
    for (size_t si = 0; si < spec.settings.size(); ++si) {
      const Cell& cell = cells[{c.label, scenario_names[si]}];
      const metrics::Interval w = metrics::Wilson(cell.successes, cell.done);
      missing_total += static_cast<int>(cell.missing.size());
      error_total += cell.errors;
      ordered_json failures = ordered_json::object();
      for (const auto& [why, n] : cell.failures) failures[why] = n;
      out_cells.push_back({{"label", c.label},
                           {"controller", c.controller},
                           {"privileged", cell.privileged},
                           {"setting", spec.settings[si]},
                           {"scenario", scenario_names[si]},
                           {"planned", spec.episodes},
                           {"n", cell.done},
                           {"successes", cell.successes},
                           {"rate", cell.done ? static_cast<double>(cell.successes) / cell.done : 0.0},
                           {"wilson_low", w.low},
                           {"wilson_high", w.high},
                           {"errors", cell.errors},
                           {"missing", cell.missing},
                           {"failures", failures},
                           {"median_success_sim_time_s", Median(cell.success_sim_s)},
                           {"speed",
                            {{"median_real_time_factor", Median(cell.rtf)},
                             {"median_wall_time_s", Median(cell.wall)},
                             {"episodes_timed", cell.rtf.size()},
                             {"modelled_compute_per_sim_s", Median(cell.compute_per_sim_s)},
                             {"traces_read", cell.compute_per_sim_s.size()}}}});
    }

  ordered_json shard_map = ordered_json::array();
  ordered_json shard_runs = ordered_json::array();
  for (int i = 0; i < spec.shards; ++i) {
    ordered_json episodes = ordered_json::array();
    for (const Planned& p : planned)
      if (p.shard == i) episodes.push_back(p.controller->label + "/" + p.scenario + "/" + std::to_string(p.seed));
    shard_map.push_back({{"shard", i}, {"episodes", episodes}});
    const std::string record = ShardDir(out_dir, i) + "/shard.json";
    ordered_json runs = ordered_json::array();
    double wall = 0.0;
    if (fs::exists(record)) {
      runs = ReadJson(record)["runs"];
      for (const auto& r : runs) wall += r["wall_time_s"].get<double>();
    }
    shard_runs.push_back({{"shard", i}, {"ran", !runs.empty()}, {"wall_time_s", wall}, {"runs", runs}});
  }

  ordered_json merged;
  merged["sweep"] = {{"name", spec.name},
                     {"file", spec.source},
                     {"hash", config::TextHash(spec.text)},
                     {"text", spec.text},
                     {"episodes_per_cell", spec.episodes},
                     {"first_episode", spec.first_episode},
                     {"shards", spec.shards}};
  merged["provenance"] = ProvenanceJson(episode::CurrentProvenance());
  merged["controllers"] = plan["controllers"];
  merged["complete"] = missing_total == 0;
  merged["missing_episodes"] = missing_total;
  merged["error_episodes"] = error_total;
  merged["warnings"] = warnings;
  merged["cells"] = out_cells;
  merged["shard_rule"] = "job k of a cell (settings in order, episodes in order) runs in shard k mod shards";
  merged["shards"] = shard_runs;
  merged["shard_map"] = shard_map;

  WriteAtomically(out_dir + "/merged.json", merged.dump(2) + "\n");
  for (const std::string& r : spec.reports) {
    if (r == "markdown") WriteAtomically(out_dir + "/sweep.md", SweepMarkdown(merged));
    if (r == "csv") WriteAtomically(out_dir + "/sweep.csv", SweepCsv(merged));
  }
  return merged;
}

std::string SweepMarkdown(const ordered_json& m) {
  std::ostringstream s;
  s << "# Sweep " << m["sweep"]["name"].get<std::string>() << "\n\n";
  if (!m["complete"].get<bool>())
    s << "**INCOMPLETE: " << m["missing_episodes"].get<int>()
      << " planned episodes have no result (failed or unfinished shards, listed below).**\n\n";
  // Rows: controllers (labels), columns: settings.
  std::vector<std::string> labels, settings;
  for (const auto& c : m["cells"]) {
    const std::string l = c["label"], st = c["setting"];
    if (std::find(labels.begin(), labels.end(), l) == labels.end()) labels.push_back(l);
    if (std::find(settings.begin(), settings.end(), st) == settings.end()) settings.push_back(st);
  }
  s << "Success rate, successes/n and 95% Wilson interval per cell.\n\n| controller |";
  for (const std::string& st : settings) s << " " << st << " |";
  s << "\n|---|";
  for (size_t i = 0; i < settings.size(); ++i) s << "---|";
  s << "\n";
  for (const std::string& l : labels) {
    s << "| " << l;
    for (const auto& c : m["cells"])
      if (c["label"] == l && c["privileged"].get<bool>()) {
        s << " (privileged)";
        break;
      }
    s << " |";
    for (const std::string& st : settings)
      for (const auto& c : m["cells"]) {
        if (c["label"] != l || c["setting"] != st) continue;
        s << " " << Fixed(100 * c["rate"].get<double>(), 0) << "% (" << c["successes"].get<int>() << "/"
          << c["n"].get<int>() << ") [" << Fixed(100 * c["wilson_low"].get<double>(), 0) << ", "
          << Fixed(100 * c["wilson_high"].get<double>(), 0) << "]";
        if (!c["missing"].empty()) s << " **" << c["missing"].size() << " missing**";
        if (c["errors"].get<int>() > 0) s << " " << c["errors"].get<int>() << " errors";
        s << " |";
      }
    s << "\n";
  }
  s << "\n## Speed\n\n| controller | setting | median real-time factor | median wall s/episode | modelled compute "
       "s per sim s | median sim s to success |\n|---|---|---|---|---|---|\n";
  for (const auto& c : m["cells"])
    s << "| " << c["label"].get<std::string>() << " | " << c["setting"].get<std::string>() << " | "
      << Fixed(c["speed"]["median_real_time_factor"].get<double>(), 2) << " | "
      << Fixed(c["speed"]["median_wall_time_s"].get<double>(), 2) << " | "
      << Fixed(c["speed"]["modelled_compute_per_sim_s"].get<double>(), 3) << " | "
      << Fixed(c["median_success_sim_time_s"].get<double>(), 1) << " |\n";
  bool any = false;
  for (const auto& c : m["cells"]) {
    if (c["missing"].empty() && c["failures"].empty()) continue;
    if (!any) s << "\n## Failures and missing episodes\n\n";
    any = true;
    s << "- " << c["label"].get<std::string>() << " / " << c["setting"].get<std::string>() << ":";
    for (const auto& [why, n] : c["failures"].items()) s << " " << n.get<int>() << "x \"" << why << "\";";
    if (!c["missing"].empty()) {
      s << " missing:";
      for (const auto& e : c["missing"]) s << " " << e.get<std::string>() << ";";
    }
    s << "\n";
  }
  const auto& p = m["provenance"];
  s << "\n## Provenance\n\n- commit " << p["commit"].get<std::string>() << ", merged on "
    << p["host"].get<std::string>() << " (" << p["cpu"].get<std::string>() << ") at "
    << p["time_utc"].get<std::string>() << "\n- sweep file " << m["sweep"]["file"].get<std::string>() << ", hash "
    << m["sweep"]["hash"].get<std::string>() << "\n";
  for (const auto& c : m["controllers"]) {
    s << "- " << c["label"].get<std::string>() << ": controller " << c["controller"].get<std::string>();
    if (!c["config_file"].get<std::string>().empty()) s << ", config " << c["config_file"].get<std::string>();
    for (const auto& o : c["overrides"]) s << ", --set " << o.get<std::string>();
    s << "\n";
  }
  for (const auto& sh : m["shards"]) {
    s << "- shard " << sh["shard"].get<int>() << ": ";
    if (!sh["ran"].get<bool>()) {
      s << "**never ran**\n";
      continue;
    }
    s << Fixed(sh["wall_time_s"].get<double>(), 1) << " s wall in " << sh["runs"].size() << " run(s) on";
    for (const auto& r : sh["runs"]) s << " " << r["host"].get<std::string>();
    s << "\n";
  }
  s << "\nThe resolved configs (every controller setting) and the shard map are in merged.json.\n";
  return s.str();
}

std::string SweepCsv(const ordered_json& m) {
  std::ostringstream s;
  s << "controller,setting,scenario,n,successes,rate,wilson_low,wilson_high,errors,missing,median_real_time_factor,"
       "median_wall_time_s,modelled_compute_per_sim_s,median_success_sim_time_s\n";
  for (const auto& c : m["cells"])
    s << c["label"].get<std::string>() << "," << c["setting"].get<std::string>() << ","
      << c["scenario"].get<std::string>() << "," << c["n"].get<int>() << "," << c["successes"].get<int>() << ","
      << Fixed(c["rate"].get<double>(), 4) << "," << Fixed(c["wilson_low"].get<double>(), 4) << ","
      << Fixed(c["wilson_high"].get<double>(), 4) << "," << c["errors"].get<int>() << "," << c["missing"].size() << ","
      << Fixed(c["speed"]["median_real_time_factor"].get<double>(), 3) << ","
      << Fixed(c["speed"]["median_wall_time_s"].get<double>(), 3) << ","
      << Fixed(c["speed"]["modelled_compute_per_sim_s"].get<double>(), 4) << ","
      << Fixed(c["median_success_sim_time_s"].get<double>(), 2) << "\n";
  return s.str();
}

}  // namespace tts::eval
