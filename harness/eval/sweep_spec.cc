#include "harness/eval/sweep_spec.h"

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "common/config/data_path.h"
#include "common/config/text_hash.h"
#include "common/config/yaml_config.h"
#include "harness/eval/sweep.h"

namespace tts::eval {

using config::ConfigError;
using config::ConfigNode;

namespace {

std::vector<std::string> Strings(const ConfigNode& node) {
  if (!node.IsSequence()) node.Fail("a list of strings");
  std::vector<std::string> out;
  for (size_t i = 0; i < node.size(); ++i) out.push_back(node[i].AsString());
  return out;
}

SweepController ReadController(const ConfigNode& n) {
  n.RequireOnlyKeys({"label", "controller", "config", "set"});
  SweepController c;
  c.controller = n["controller"].AsString();
  c.label = n.Get("label", c.controller);
  if (!std::regex_match(c.label, std::regex("[A-Za-z0-9_.-]+")))
    n["label"].Fail("a label of letters, digits, '_', '.' or '-' (it names a folder)");
  c.config = n.Get("config", std::string());
  if (!c.config.empty()) {
    c.config = config::ResolveDataPath(c.config);
    if (!std::filesystem::is_regular_file(c.config)) n["config"].Fail("an existing controller config file");
  }
  if (n.Has("set")) c.overrides = Strings(n["set"]);
  return c;
}

}  // namespace

SweepSpec LoadSweepSpec(const std::string& path) {
  SweepSpec s;
  s.source = path;
  {
    std::ifstream f(path);
    if (!f) throw ConfigError(path + ": cannot open the file");
    std::stringstream text;
    text << f.rdbuf();
    s.text = text.str();
  }
  const ConfigNode root = ConfigNode::Parse(s.text, path);
  if (!root.IsMap()) root.Fail("a map with name, controllers, settings, episodes");
  root.RequireOnlyKeys(
      {"name", "controllers", "settings", "episodes", "first_episode", "shards", "traces", "reports", "slurm"});
  s.name = root["name"].AsString();
  if (!std::regex_match(s.name, std::regex("[A-Za-z0-9_.-]+")))
    root["name"].Fail("a name of letters, digits, '_', '.' or '-'");
  const ConfigNode controllers = root["controllers"];
  if (!controllers.IsSequence() || controllers.size() == 0) controllers.Fail("a non-empty list of controllers");
  std::set<std::string> labels;
  for (size_t i = 0; i < controllers.size(); ++i) {
    s.controllers.push_back(ReadController(controllers[i]));
    if (!labels.insert(s.controllers.back().label).second)
      controllers[i].Fail("a label of its own (give 'label:' to tell two entries of '" +
                          s.controllers.back().controller + "' apart)");
  }
  s.settings = Strings(root["settings"]);
  if (s.settings.empty()) root["settings"].Fail("a non-empty list of settings");
  for (size_t i = 0; i < s.settings.size(); ++i)
    if (!std::filesystem::is_regular_file(ScenarioPath(s.settings[i])))
      root["settings"][i].Fail("a setting name (scenarios/settings/NAME.yaml) or scenario file that exists");
  if (std::set<std::string>(s.settings.begin(), s.settings.end()).size() != s.settings.size())
    root["settings"].Fail("each setting once");
  s.episodes = root["episodes"].AsInt();
  if (s.episodes < 1) root["episodes"].Fail("at least 1");
  s.first_episode = root.Get("first_episode", 0);
  if (s.first_episode < 0) root["first_episode"].Fail("a whole number >= 0");
  s.shards = root.Get("shards", 1);
  if (s.shards < 1 || s.shards > 10000) root["shards"].Fail("a whole number in [1, 10000]");
  s.traces = root.Get("traces", true);
  s.reports = root.Has("reports") ? Strings(root["reports"]) : std::vector<std::string>{"markdown", "csv", "json"};
  for (size_t i = 0; i < s.reports.size(); ++i)
    if (s.reports[i] != "markdown" && s.reports[i] != "csv" && s.reports[i] != "json")
      root["reports"][i].Fail("one of markdown, csv, json");
  if (root.Has("slurm")) {
    const ConfigNode n = root["slurm"];
    n.RequireOnlyKeys({"partition", "time_limit", "cpus_per_task", "max_parallel"});
    s.slurm.partition = n.Get("partition", std::string());
    s.slurm.time_limit = n.Get("time_limit", s.slurm.time_limit);
    if (!std::regex_match(s.slurm.time_limit, std::regex("([0-9]+-)?[0-9]+(:[0-9]{2}){0,2}")))
      n["time_limit"].Fail("a Slurm time such as 01:00:00 or 2-00:00:00");
    s.slurm.cpus_per_task = n.Get("cpus_per_task", 1);
    if (s.slurm.cpus_per_task < 1) n["cpus_per_task"].Fail("at least 1");
    s.slurm.max_parallel = n.Get("max_parallel", 0);
    if (s.slurm.max_parallel < 0) n["max_parallel"].Fail("a whole number >= 0");
  }
  return s;
}

}  // namespace tts::eval
