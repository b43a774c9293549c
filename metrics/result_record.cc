#include "metrics/result_record.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <tuple>

namespace tts::metrics {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

template <std::size_t N>
bool OneOf(const std::string& value, const char* const (&options)[N]) {
  return std::find(std::begin(options), std::end(options), value) != std::end(options);
}

template <std::size_t N>
std::string Join(const char* const (&options)[N]) {
  std::string out;
  for (const char* o : options) out += (out.empty() ? "\"" : "|\"") + std::string(o) + "\"";
  return out;
}

bool IsHex(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isxdigit(c) != 0; });
}

// The first schema violation of `r`, or "" if there is none.
std::string FirstProblem(const ResultRecord& r) {
  static const char* const kOutcomes[] = {kOutcomeSuccess, kOutcomeTimeLimit, kOutcomeDeclaredFailure, kOutcomeError};
  auto quoted = [](const std::string& s) { return "\"" + s + "\""; };
  if (r.schema_version != kResultSchemaVersion)
    return "schema_version: expected " + std::to_string(kResultSchemaVersion) + ", got " +
           std::to_string(r.schema_version);
  for (size_t i = 0; i < r.perturbations.size(); ++i) {
    const PerturbationRecord& p = r.perturbations[i];
    const std::string key = "perturbations[" + std::to_string(i) + "]";
    if (p.name.empty()) return key + ".name: expected a non-empty string";
    if (!OneOf(p.realized, kRealized))
      return key + ".realized: expected one of " + Join(kRealized) + ", got " + quoted(p.realized);
    if (p.expected_firings < 1 || p.firings < 0 || p.firings > p.expected_firings)
      return key + ".firings: expected in [0, expected_firings >= 1], got " + std::to_string(p.firings) + " of " +
             std::to_string(p.expected_firings);
    if ((p.realized == "none") != (p.firings == 0))
      return key + ".realized: \"none\" exactly when it never fired, got " + quoted(p.realized) + " with " +
             std::to_string(p.firings) + " firings";
  }
  if (r.scenario.empty()) return "scenario: expected a non-empty string";
  if (!OneOf(r.family, kFamilies)) return "family: expected one of " + Join(kFamilies) + ", got " + quoted(r.family);
  if (!OneOf(r.setting, kSettings)) return "setting: expected one of " + Join(kSettings) + ", got " + quoted(r.setting);
  if (r.controller.empty()) return "controller: expected a non-empty string";
  if (r.episode_index < 0) return "episode_index: expected >= 0, got " + std::to_string(r.episode_index);
  if (!IsHex(r.config_hash)) return "config_hash: expected a non-empty hex string, got " + quoted(r.config_hash);
  if (!r.resolved_config.is_object())
    return std::string("resolved_config: expected an object, got ") + r.resolved_config.type_name();
  if (!OneOf(r.outcome, kOutcomes)) return "outcome: expected one of " + Join(kOutcomes) + ", got " + quoted(r.outcome);
  if (r.success != (r.outcome == kOutcomeSuccess))
    return std::string("success: is ") + (r.success ? "true" : "false") + " but outcome is " + quoted(r.outcome);
  if (r.success && !r.failure_reason.empty())
    return "failure_reason: expected empty on success, got " + quoted(r.failure_reason);
  if (r.outcome != kOutcomeError && !r.error.empty())
    return "error: expected empty unless outcome is \"error\", got " + quoted(r.error);
  if (r.subgoals_total < 0) return "subgoals_total: expected >= 0, got " + std::to_string(r.subgoals_total);
  if (r.subgoals_reached < 0 || r.subgoals_reached > r.subgoals_total)
    return "subgoals_reached: expected in [0, subgoals_total = " + std::to_string(r.subgoals_total) + "], got " +
           std::to_string(r.subgoals_reached);
  if (!std::isfinite(r.sim_time_s) || r.sim_time_s < 0)
    return "sim_time_s: expected a finite number >= 0, got " + std::to_string(r.sim_time_s);
  if (!std::isfinite(r.wall_time_s) || r.wall_time_s < 0)
    return "wall_time_s: expected a finite number >= 0, got " + std::to_string(r.wall_time_s);
  return "";
}

// Typed access to the keys of a JSON object, with errors that name the source and the key.
class Reader {
 public:
  Reader(const std::string& source, const Json& object, std::string prefix = "")
      : source_(source), object_(object), prefix_(std::move(prefix)) {}

  [[noreturn]] void Fail(const std::string& key, const std::string& what) const {
    throw std::runtime_error(source_ + ": key '" + prefix_ + key + "': " + what);
  }

  const Json& Get(const std::string& key) const {
    auto it = object_.find(key);
    if (it == object_.end()) Fail(key, "missing");
    return *it;
  }

  std::string String(const std::string& key) const {
    const Json& v = Get(key);
    if (!v.is_string()) Fail(key, "expected a string, got " + Describe(v));
    return v.get<std::string>();
  }
  bool Bool(const std::string& key) const {
    const Json& v = Get(key);
    if (!v.is_boolean()) Fail(key, "expected true or false, got " + Describe(v));
    return v.get<bool>();
  }
  int Int(const std::string& key) const {
    const Json& v = Get(key);
    if (!v.is_number_integer()) Fail(key, "expected an integer, got " + Describe(v));
    const auto i = v.get<std::int64_t>();
    if (v.is_number_unsigned() && v.get<std::uint64_t>() > static_cast<std::uint64_t>(std::numeric_limits<int>::max()))
      Fail(key, "integer out of range: " + v.dump());
    if (i < std::numeric_limits<int>::min() || i > std::numeric_limits<int>::max())
      Fail(key, "integer out of range: " + v.dump());
    return static_cast<int>(i);
  }
  std::uint64_t Uint64(const std::string& key) const {
    const Json& v = Get(key);
    if (!v.is_number_unsigned()) Fail(key, "expected a non-negative integer, got " + Describe(v));
    return v.get<std::uint64_t>();
  }
  double Double(const std::string& key) const {
    const Json& v = Get(key);
    if (!v.is_number()) Fail(key, "expected a number, got " + Describe(v));
    return v.get<double>();
  }
  const Json& Object(const std::string& key) const {
    const Json& v = Get(key);
    if (!v.is_object()) Fail(key, "expected an object, got " + Describe(v));
    return v;
  }

 private:
  static std::string Describe(const Json& v) {
    std::string text = v.dump();
    if (text.size() > 40) text = text.substr(0, 37) + "...";
    return std::string(v.type_name()) + " " + text;
  }

  const std::string& source_;
  const Json& object_;
  std::string prefix_;
};

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read result file '" + path + "': " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw std::runtime_error("error reading result file '" + path + "'");
  return text.str();
}

}  // namespace

bool operator==(const Provenance& a, const Provenance& b) {
  return std::tie(a.commit, a.host, a.cpu, a.start_time_utc, a.tts_version) ==
         std::tie(b.commit, b.host, b.cpu, b.start_time_utc, b.tts_version);
}

bool operator==(const PerturbationRecord& a, const PerturbationRecord& b) {
  return std::tie(a.name, a.realized, a.firings, a.expected_firings, a.what) ==
         std::tie(b.name, b.realized, b.firings, b.expected_firings, b.what);
}

bool ResultRecord::FullyPerturbed() const {
  return std::all_of(perturbations.begin(), perturbations.end(),
                     [](const PerturbationRecord& p) { return p.realized == "full"; });
}

bool operator==(const ResultRecord& a, const ResultRecord& b) {
  return std::tie(a.schema_version, a.scenario, a.family, a.setting, a.controller, a.privileged, a.seed,
                  a.episode_index, a.config_hash, a.resolved_config, a.success, a.outcome, a.failure_reason,
                  a.subgoals_reached, a.subgoals_total, a.sim_time_s, a.wall_time_s, a.error, a.perturbations,
                  a.provenance) == std::tie(b.schema_version, b.scenario, b.family, b.setting, b.controller,
                                            b.privileged, b.seed, b.episode_index, b.config_hash, b.resolved_config,
                                            b.success, b.outcome, b.failure_reason, b.subgoals_reached,
                                            b.subgoals_total, b.sim_time_s, b.wall_time_s, b.error, b.perturbations,
                                            b.provenance);
}

void ValidateResult(const ResultRecord& record) {
  const std::string problem = FirstProblem(record);
  if (!problem.empty()) throw std::invalid_argument("invalid result record: " + problem);
}

std::string ToJson(const ResultRecord& r) {
  ValidateResult(r);
  Json j;
  j["schema_version"] = r.schema_version;
  j["scenario"] = r.scenario;
  j["family"] = r.family;
  j["setting"] = r.setting;
  j["controller"] = r.controller;
  j["privileged"] = r.privileged;
  j["seed"] = r.seed;
  j["episode_index"] = r.episode_index;
  j["config_hash"] = r.config_hash;
  j["resolved_config"] = r.resolved_config;
  j["success"] = r.success;
  j["outcome"] = r.outcome;
  j["failure_reason"] = r.failure_reason;
  j["subgoals_reached"] = r.subgoals_reached;
  j["subgoals_total"] = r.subgoals_total;
  j["sim_time_s"] = r.sim_time_s;
  j["wall_time_s"] = r.wall_time_s;
  j["error"] = r.error;
  Json perturbations = Json::array();
  for (const PerturbationRecord& q : r.perturbations)
    perturbations.push_back({{"name", q.name},
                             {"realized", q.realized},
                             {"firings", q.firings},
                             {"expected_firings", q.expected_firings},
                             {"what", q.what}});
  j["perturbations"] = std::move(perturbations);
  Json p;
  p["commit"] = r.provenance.commit;
  p["host"] = r.provenance.host;
  p["cpu"] = r.provenance.cpu;
  p["start_time_utc"] = r.provenance.start_time_utc;
  p["tts_version"] = r.provenance.tts_version;
  j["provenance"] = std::move(p);
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

ResultRecord ResultFromJson(const std::string& text, const std::string& source) {
  Json j;
  try {
    j = Json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw std::runtime_error(source + ": not valid JSON (" + e.what() + ")");
  }
  if (!j.is_object()) throw std::runtime_error(source + ": expected a JSON object, got " + j.type_name());

  const Reader in(source, j);
  ResultRecord r;
  const int version = in.Int("schema_version");
  if (version != kResultSchemaVersion && version != 1)
    in.Fail("schema_version",
            "expected 1 or " + std::to_string(kResultSchemaVersion) + ", got " + std::to_string(version));
  r.scenario = in.String("scenario");
  r.family = in.String("family");
  r.setting = in.String("setting");
  r.controller = in.String("controller");
  r.privileged = in.Bool("privileged");
  r.seed = in.Uint64("seed");
  r.episode_index = in.Int("episode_index");
  r.config_hash = in.String("config_hash");
  r.resolved_config = in.Object("resolved_config");
  r.success = in.Bool("success");
  r.outcome = in.String("outcome");
  r.failure_reason = in.String("failure_reason");
  r.subgoals_reached = in.Int("subgoals_reached");
  r.subgoals_total = in.Int("subgoals_total");
  r.sim_time_s = in.Double("sim_time_s");
  r.wall_time_s = in.Double("wall_time_s");
  r.error = in.String("error");
  if (version >= 2) {
    const Json& list = in.Get("perturbations");
    if (!list.is_array()) in.Fail("perturbations", std::string("expected a list, got ") + list.type_name());
    for (size_t i = 0; i < list.size(); ++i) {
      const std::string prefix = "perturbations[" + std::to_string(i) + "].";
      if (!list[i].is_object()) in.Fail(prefix.substr(0, prefix.size() - 1), "expected an object");
      const Reader q(source, list[i], prefix);
      PerturbationRecord p;
      p.name = q.String("name");
      p.realized = q.String("realized");
      p.firings = q.Int("firings");
      p.expected_firings = q.Int("expected_firings");
      const Json& what = q.Get("what");
      if (!what.is_array()) q.Fail("what", "expected a list of strings");
      for (const Json& w : what) {
        if (!w.is_string()) q.Fail("what", "expected a list of strings");
        p.what.push_back(w.get<std::string>());
      }
      r.perturbations.push_back(std::move(p));
    }
  }
  const Reader prov(source, in.Object("provenance"), "provenance.");
  r.provenance.commit = prov.String("commit");
  r.provenance.host = prov.String("host");
  r.provenance.cpu = prov.String("cpu");
  r.provenance.start_time_utc = prov.String("start_time_utc");
  r.provenance.tts_version = prov.String("tts_version");

  // Each problem names its key first: "family: expected ...".
  const std::string problem = FirstProblem(r);
  if (!problem.empty()) {
    const auto colon = problem.find(':');
    in.Fail(problem.substr(0, colon), problem.substr(colon + 2));
  }
  return r;
}

ResultRecord LoadResult(const std::string& path) { return ResultFromJson(ReadFile(path), path); }

void SaveResultAtomically(const ResultRecord& record, const std::string& path) {
  const std::string text = ToJson(record);  // validates before anything touches the disk
  const fs::path parent = fs::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty()) fs::create_directories(parent, ec);
  if (ec)
    throw std::runtime_error("cannot create directory '" + parent.string() + "' for result '" + path +
                             "': " + ec.message());

  const std::string tmp = path + kResultTemporaryInfix + std::to_string(::getpid());
  auto fail = [&](const std::string& what) {
    const std::string reason = std::strerror(errno);
    ::unlink(tmp.c_str());
    throw std::runtime_error("cannot save result '" + path + "': " + what + " '" + tmp + "': " + reason);
  };
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail("open");
  std::size_t written = 0;
  while (written < text.size()) {
    const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      ::close(fd);
      fail("write");
    }
    written += static_cast<std::size_t>(n);
  }
  // fsync so that after a crash of the machine the renamed file has its contents.
  if (::fsync(fd) != 0) {
    ::close(fd);
    fail("fsync");
  }
  if (::close(fd) != 0) fail("close");
  if (::rename(tmp.c_str(), path.c_str()) != 0) fail("rename");
}

std::vector<ResultRecord> LoadResultsDir(const std::string& dir, std::vector<std::string>* warnings, LoadStats* stats) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw std::runtime_error("results directory '" + dir +
                             "' does not exist or is not a "
                             "directory");
  auto warn = [&](const std::string& w) {
    if (warnings) warnings->push_back(w);
  };

  std::vector<std::string> paths;
  fs::recursive_directory_iterator it(dir, fs::directory_options::skip_permission_denied, ec);
  if (ec) throw std::runtime_error("cannot list results directory '" + dir + "': " + ec.message());
  for (; it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (ec) {
      warn("error while listing '" + dir + "': " + ec.message());
      break;
    }
    std::error_code type_ec;
    if (it->is_regular_file(type_ec) && it->path().extension() == ".json") paths.push_back(it->path().string());
  }
  // Directory order is unspecified; sorted paths make "the first" of duplicates well defined.
  std::sort(paths.begin(), paths.end());

  LoadStats local;
  local.files_found = static_cast<int>(paths.size());
  std::vector<ResultRecord> records;
  std::map<std::tuple<std::string, std::string, std::uint64_t>, std::size_t> first;
  std::vector<std::string> origin;  // path of records[i]
  for (const std::string& path : paths) {
    ResultRecord r;
    try {
      r = LoadResult(path);
    } catch (const std::exception& e) {
      ++local.files_skipped;
      warn("skipped '" + path + "': " + e.what());
      continue;
    }
    const auto key = std::make_tuple(r.scenario, r.controller, r.seed);
    const auto [pos, inserted] = first.emplace(key, records.size());
    if (!inserted) {
      ++local.duplicates;
      const ResultRecord& kept = records[pos->second];
      std::string w = "duplicate episode (" + r.scenario + ", " + r.controller + ", seed " + std::to_string(r.seed) +
                      ") in '" + path + "' ignored; kept '" + origin[pos->second] + "'";
      if (kept.config_hash != r.config_hash)
        w += " (config_hash differs: " + kept.config_hash + " kept, " + r.config_hash + " ignored)";
      warn(w);
      continue;
    }
    origin.push_back(path);
    records.push_back(std::move(r));
  }
  if (stats) *stats = local;
  return records;
}

}  // namespace tts::metrics
