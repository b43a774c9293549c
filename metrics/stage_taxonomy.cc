#include "metrics/stage_taxonomy.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <ostream>
#include <set>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace tts::metrics {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr double kMissedChangeS = 2.0;  // a subgoal held this long without the controller moving on
// A grasp that closed with the TCP this far from the subject's centre (above it, or beside it
// in the hand's plane) or turned this far against its sides missed it.
constexpr double kClosedOffMm = 15.0;
constexpr double kClosedTurnedDeg = 20.0;

std::string TripletString(const json& t) {
  return "(" + t.at(0).get<std::string>() + ", " + t.at(1).get<std::string>() + ", " + t.at(2).get<std::string>() +
         ")";
}

// "(a, r, b)" -> a, r, b.
std::vector<std::string> Parts(const std::string& triplet) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : triplet.substr(1, triplet.size() >= 2 ? triplet.size() - 2 : 0)) {
    if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else if (c != ' ') {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

struct Issued {
  double t = 0;
  std::string triplet;
};

// Where the hand closed against the subject, from a grasp_start line (harness/episode/grasp_probe.h:
// the TCP's offset from the subject's centre in the TCP frame, z towards the fingertips).
std::string HowItClosed(const std::optional<json>& grasp) {
  if (!grasp) return " (never closed on it)";
  const json& o = grasp->value("offset_mm", json::array());
  if (o.size() != 3) return "";
  const double x = o[0].get<double>(), y = o[1].get<double>(), z = o[2].get<double>();
  if (z < -kClosedOffMm) return " (closed above it)";
  if (std::hypot(x, y) > kClosedOffMm) return " (closed beside it)";
  if (std::abs(grasp->value("yaw_deg", 0.0)) > kClosedTurnedDeg) return " (closed turned against its sides)";
  return " (closed on it, lost it)";
}

}  // namespace

EpisodeStages AttributeStages(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the trace");
  std::set<std::string> truth;
  std::vector<Issued> issued;
  // Per issued subgoal: ever held while active; when it last started holding (-1: not holding).
  std::vector<bool> achieved;
  double holds_since = -1;
  bool grasped = false, grasped_ever = false, over_ever = false;
  // The last grasp the harness saw start on the last subgoal's subject (its "grasp_start" line).
  std::optional<json> last_grasp;
  double unseen_since = -1, unseen_total = 0;
  std::string planner_failure;
  EpisodeStages e;
  bool has_outcome = false;
  double t_end = 0;
  std::string line;
  int line_no = 0;
  auto subject = [&]() { return issued.empty() ? std::string() : Parts(issued.back().triplet).front(); };
  auto on_truth_changed = [&](double t) {
    if (issued.empty()) return;
    const bool holds = truth.count(issued.back().triplet) > 0;
    if (holds) {
      achieved.back() = true;
      if (holds_since < 0) holds_since = t;
    } else {
      holds_since = -1;
    }
    const std::string x = subject();
    grasped = truth.count("(gripper, grasped, " + x + ")") > 0;
    grasped_ever = grasped_ever || grasped;
    over_ever = over_ever || truth.count("(gripper, over, " + x + ")") > 0;
  };
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    json j;
    try {
      j = json::parse(line);
    } catch (const json::exception&) {
      throw std::runtime_error(path + ": line " + std::to_string(line_no) + " is not JSON");
    }
    const std::string type = j.value("type", "");
    const double t = j.value("t", 0.0);
    if (type == "episode_start") {
      for (const json& r : j.value("relations", json::array())) truth.insert(TripletString(r));
    } else if (type == "relations") {
      for (const json& c : j.value("changes", json::array())) {
        truth.erase(c.value("from", ""));
        truth.insert(c.value("to", ""));
      }
      on_truth_changed(t);
    } else if (type == "subgoal") {
      issued.push_back({t, TripletString(j.at("triplet"))});
      achieved.push_back(false);
      holds_since = -1;
      grasped_ever = over_ever = false;
      last_grasp.reset();
      unseen_total = 0;  // counted for the last subgoal only
      if (unseen_since >= 0) unseen_since = t;
      on_truth_changed(t);
    } else if (type == "grasp_start") {
      if (!issued.empty() && j.value("object", "") == subject()) last_grasp = j;
    } else if (type == "controller_event") {
      const std::string ev = j.value("event", "");
      if (ev.rfind("perception:", 0) == 0) {
        if (ev.find("not perceived") != std::string::npos && unseen_since < 0) unseen_since = t;
        if (ev.find("perceived again") != std::string::npos && unseen_since >= 0) {
          unseen_total += t - unseen_since;
          unseen_since = -1;
        }
      }
    } else if (type == "outcome") {
      has_outcome = true;
      t_end = t;
      e.outcome = j.value("outcome", "");
      e.success = j.value("success", false);
      if (e.outcome == "declared_failure") planner_failure = j.value("reason", "");
      if (e.outcome == "error") {
        e.detail = j.value("reason", "");
        if (e.detail.rfind("error: ", 0) == 0) e.detail = e.detail.substr(7);
      }
    }
  }
  if (!has_outcome) throw std::runtime_error(path + ": the trace has no outcome line (the episode did not finish)");
  for (size_t i = 0; i < issued.size(); ++i) e.subgoals.push_back({issued[i].triplet, achieved[i]});
  if (e.success) return e;
  if (unseen_since >= 0) unseen_total += t_end - unseen_since;
  auto fault = [&](const std::string& stage, const std::string& detail) {
    e.stage = stage;
    e.detail = detail;
    return e;
  };
  if (e.outcome == "error") return fault("error", e.detail);
  if (!planner_failure.empty() && planner_failure.rfind("planner", 0) == 0) return fault("planner", "gave up");
  if (issued.empty()) return fault("planner", "no subgoal issued");
  const auto first_missed = std::find(achieved.begin(), achieved.end(), false);
  if (first_missed == achieved.end()) {
    if (holds_since >= 0 && t_end - holds_since >= kMissedChangeS)
      return fault("relation", "missed change: the last subgoal held, no next one");
    return fault("planner", "every subgoal held; the goal did not");
  }
  const size_t k = static_cast<size_t>(first_missed - achieved.begin());
  if (k + 1 < issued.size()) return fault("relation", "moved on from a subgoal that did not hold");
  const double active = t_end - issued.back().t;
  if (active > 0 && unseen_total > 0.5 * active) return fault("perception", "subgoal's instances not perceived");
  if (!grasped_ever) return over_ever ? fault("grasp", "over the subject, never grasped it" + HowItClosed(last_grasp))
                                      : fault("policy", "the subject not reached");
  if (grasped) return fault("time-out", "still carrying the subject");
  return fault("policy", "the subject released off target");
}

StageTable BuildStageTable(const std::string& dir) {
  StageTable table;
  std::vector<fs::path> traces;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file() && name.size() > 12 && name.substr(name.size() - 12) == ".trace.jsonl")
      traces.push_back(entry.path());
  }
  std::sort(traces.begin(), traces.end());
  for (const fs::path& p : traces) {
    // DIR/.../<controller>/<scenario>/epNNN_seedS.trace.jsonl
    const std::string scenario = p.parent_path().filename().string();
    const std::string controller = p.parent_path().parent_path().filename().string();
    const EpisodeStages s = AttributeStages(p.string());
    const auto cell = std::make_pair(controller, scenario);
    ++table.stages[cell][s.success ? "success" : s.stage];
    if (!s.success) ++table.details[s.stage + ": " + s.detail];
    for (const SubgoalOutcome& g : s.subgoals) {
      const std::vector<std::string> parts = Parts(g.triplet);
      auto& counts = table.subgoals[cell][parts.size() == 3 ? parts[1] : "?"];
      counts.first += g.achieved;
      ++counts.second;
    }
    ++table.traces;
  }
  return table;
}

void WriteStageTable(const StageTable& table, std::ostream& out) {
  const std::vector<std::string> stages = {"success", "perception", "relation", "planner", "policy",
                                           "grasp",   "time-out",   "error"};
  out << "## Failures by stage (from " << table.traces << " traces)\n\n"
      << "Rules: metrics/stage_taxonomy.h. The track prior is an input of the policy; a trace does not tell the "
         "two apart.\n\n| controller | setting |";
  for (const auto& s : stages) out << " " << s << " |";
  out << "\n|---|---|";
  for (size_t i = 0; i < stages.size(); ++i) out << "---|";
  out << "\n";
  for (const auto& [cell, counts] : table.stages) {
    out << "| " << cell.first << " | " << cell.second << " |";
    for (const auto& s : stages) {
      const auto it = counts.find(s);
      out << " " << (it == counts.end() ? 0 : it->second) << " |";
    }
    out << "\n";
  }
  out << "\n## Subgoals reached while active (achieved / issued)\n\n| controller | setting | by relation |\n|---|---|---|\n";
  for (const auto& [cell, by_rel] : table.subgoals) {
    out << "| " << cell.first << " | " << cell.second << " |";
    for (const auto& [rel, c] : by_rel) out << " " << rel << " " << c.first << "/" << c.second << ";";
    out << " |\n";
  }
  std::vector<std::pair<int, std::string>> details;
  for (const auto& [d, n] : table.details) details.push_back({n, d});
  std::sort(details.rbegin(), details.rend());
  out << "\n## Commonest failure details\n\n| count | stage: detail |\n|---|---|\n";
  for (const auto& [n, d] : details) out << "| " << n << " | " << d << " |\n";
}

}  // namespace tts::metrics
