#include "harness/collect/collection.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "common/config/text_file.h"
#include "common/config/yaml_config.h"
#include "controllers/expert/expert_controller.h"
#include "harness/collect/episode_recorder.h"
#include "harness/collect/noisy_demonstrator.h"
#include "harness/collect/relation_segments.h"
#include "harness/dataset/dataset_reader.h"
#include "harness/dataset/dataset_writer.h"
#include "harness/episode/episode_runner.h"
#include "harness/eval/sweep.h"
#include "harness/process/progress.h"
#include "harness/process/worker_pool.h"
#include "scenarios/scenario_spec.h"

namespace tts::collect {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

// A worker's failure note (it is only printed): its text, or why it could not be read.
std::string NoteText(const std::string& path) {
  try {
    return config::ReadTextFile(path);
  } catch (const config::ConfigError& e) {
    return e.what();
  }
}

// What makes two collections the same (everything but how many demos).
ordered_json Request(const CollectOptions& o, const scenarios::ScenarioSpec& spec) {
  ordered_json r = {{"scenario", spec.name},
                    {"embodiment", dataset::ToString(o.embodiment)},
                    {"demonstrator", o.embodiment == dataset::Embodiment::kRobot ? "expert" : "expert, human style"},
                    {"image_size", {o.image_width, o.image_height}},
                    {"record_every", o.record_every},
                    {"min_hold_frames", o.min_hold_frames},
                    {"points_per_instance", o.tracks.points_per_instance},
                    {"annotated", o.annotated},
                    {"seed_offset", kCollectionSeedOffset}};
  // Only when there is any: a collection without noise keeps the request it always had.
  if (o.action_noise_m > 0) r["action_noise_m"] = o.action_noise_m;
  if (o.scale_trial_probability > 0) r["scale_trial_probability"] = o.scale_trial_probability;
  return r;
}

std::string PartsDir(const std::string& out) { return out + ".parts"; }
std::string PartPath(const std::string& out, int a) { return PartsDir(out) + "/attempt_" + std::to_string(a) + ".h5"; }
std::string FailedPath(const std::string& out, int a) {
  return PartsDir(out) + "/attempt_" + std::to_string(a) + ".failed";
}

// One attempt, in a worker: run, record, and leave either a part file or a failure note.
int RunAttempt(const CollectOptions& o, const scenarios::ScenarioSpec& spec, const std::string& env, int a) {
  const uint64_t seed = spec.base_seed + kCollectionSeedOffset + static_cast<uint64_t>(a);
  const bool human = o.embodiment == dataset::Embodiment::kHuman;
  controllers::expert::ExpertOptions expert_options;
  expert_options.human_style = human;
  expert_options.scale_trial_probability = o.scale_trial_probability;
  controllers::expert::ExpertController expert(expert_options);
  NoisyDemonstrator noisy(&expert, o.action_noise_m);
  const bool with_noise = o.action_noise_m > 0 && !human;
  controllers::Controller* demonstrator = with_noise ? static_cast<controllers::Controller*>(&noisy) : &expert;
  EpisodeRecorder recorder(o.embodiment, o.record_every);
  episode::RunOptions run;
  run.embodiment = o.embodiment;
  run.force_segmentation = true;
  run.camera_width = o.image_width;
  run.camera_height = o.image_height;
  run.episode_index = a;
  run.on_step = [&](const episode::StepView& step) {
    recorder.OnStep(step, with_noise ? &noisy.clean_action() : nullptr);
  };
  const metrics::ResultRecord result = episode::RunEpisode(spec, seed, demonstrator, run);
  if (!result.success) {
    std::ofstream(FailedPath(o.out, a)) << "seed " << seed << ": " << result.outcome << ": " << result.failure_reason
                                        << "\n";
    return 0;
  }
  RecordedEpisode& ep = recorder.episode();
  const std::vector<dataset::Transition> transitions =
      FindTransitions(ep.relation_codes(), ep.spec.relation_pairs, ep.spec.relation_vocabulary, o.min_hold_frames);
  const std::vector<dataset::SegmentTracks> tracks = ComputeSegmentTracks(ep, transitions, o.tracks);
  const std::string tmp = PartPath(o.out, a) + ".tmp";
  {
    dataset::DatasetWriter writer(tmp, env);
    writer.BeginDemo(ep.spec);
    for (const dataset::Sample& s : ep.samples) writer.AppendFrame(s);
    writer.EndDemo(transitions, tracks);
    writer.SetDataAttr("sim_time_ms", static_cast<int64_t>(result.sim_time_s * 1000));
    writer.Close();
  }
  fs::rename(tmp, PartPath(o.out, a));
  return 0;
}

// The options with their defaults filled in; throws std::invalid_argument for bad ones.
CollectOptions Resolved(const CollectOptions& options) {
  CollectOptions o = options;
  if (o.episodes <= 0) o.episodes = DefaultEpisodes(o.embodiment);
  if (o.max_attempts <= 0) o.max_attempts = 2 * o.episodes + 10;
  if (o.out.empty()) throw std::invalid_argument("--out: a dataset file (.h5) is needed");
  if (o.image_width <= 0 || o.image_height <= 0) throw std::invalid_argument("--size: must be positive");
  return o;
}

// The scenario, if demonstrations can be collected on it.
scenarios::ScenarioSpec CollectableScenario(const CollectOptions& o, const std::string& scenario_path) {
  scenarios::ScenarioSpec spec = scenarios::LoadScenario(scenario_path);
  if (o.embodiment == dataset::Embodiment::kRobot && spec.setting != scenarios::Setting::kSeen)
    throw std::invalid_argument("--scenario " + spec.name + ": robot demonstrations come from seen settings only (" +
                                spec.name + " is " + scenarios::ToString(spec.setting) + ")");
  if (!spec.perturbations.empty())
    throw std::invalid_argument("--scenario " + spec.name +
                                ": has perturbations; demonstrations are collected without them");
  return spec;
}

// Where an interrupted or finished collection in o.out stands.
struct ResumePoint {
  int stored = 0;    // demos in the file
  int attempts = 0;  // attempts merged
  int failed = 0;
};

// The state of an existing o.out, refused unless it holds the same request (`env`) of the same
// scenario text; nothing when there is no such file yet.
ResumePoint ReadResumePoint(const CollectOptions& o, const scenarios::ScenarioSpec& spec, const ordered_json& env,
                            const std::string& scenario_path) {
  ResumePoint at;
  if (!fs::exists(o.out)) return at;
  const ordered_json& request = env.at("collection");
  // A damaged file or another collection's: a clear error, and the file is left as it is.
  std::optional<dataset::DatasetReader> reader;
  try {
    reader.emplace(o.out);
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument(std::string(e.what()) + "; --out is not a readable dataset, left untouched");
  }
  const dataset::DatasetReader& existing = *reader;
  ordered_json had;
  try {
    had = ordered_json::parse(existing.env_args_json());
  } catch (const std::exception&) {
    throw std::invalid_argument(o.out + ": /data@env_args is not JSON; not a collection file");
  }
  if (!had.contains("collection")) throw std::invalid_argument(o.out + ": /data@env_args has no \"collection\"");
  for (const auto& [key, value] : request.items()) {
    if (!had["collection"].contains(key) || had["collection"][key] != value)
      throw std::invalid_argument(o.out + ": holds a collection with " + key + " = " +
                                  (had["collection"].contains(key) ? had["collection"][key].dump() : "(none)") +
                                  ", this request has " + value.dump() + "; use another --out");
  }
  // The same path may hold another version of the task: an edited scenario file is another
  // collection (its text is stored whole in /data@env_args).
  if (had.contains("scenario_yaml") && had["scenario_yaml"] != env.at("scenario_yaml"))
    throw std::invalid_argument(o.out + ": was collected from another version of " + scenario_path +
                                " (the file changed since); use another --out");
  at.stored = static_cast<int>(existing.demos().size());
  at.attempts = static_cast<int>(existing.DataAttr("attempts").value_or(0));
  at.failed = static_cast<int>(existing.DataAttr("failed_attempts").value_or(0));
  // A kill between merging a demo and counting its attempt: the seeds say how far it got.
  for (const dataset::DemoInfo& d : existing.demos())
    at.attempts = std::max(at.attempts, static_cast<int>(d.spec.seed - spec.base_seed - kCollectionSeedOffset) + 1);
  return at;
}

// Attempt `a` into the open `writer`: its part file as a demo (counted in `summary`), or its
// failure (its note, else the worker's crash, else "no result") printed and counted in
// `failed`. Either way the part's files are gone after.
void MergeAttempt(const CollectOptions& o, int a, const std::string& label, const std::string* crash,
                  dataset::DatasetWriter* writer, CollectSummary* summary, int* failed, process::Progress* progress) {
  const std::string part = PartPath(o.out, a);
  if (fs::exists(part)) {
    const bool annotated = summary->stored < o.annotated;
    writer->AppendDemoFrom(part, "demo_0", annotated);
    const dataset::DatasetReader r(part);
    summary->sim_time_s += static_cast<double>(r.DataAttr("sim_time_ms").value_or(0)) / 1000.0;
    ++summary->stored;
    fs::remove(part);
    progress->Done(label, annotated ? "stored (annotated)" : "stored");
    return;
  }
  std::string why = crash ? "worker " + *crash : "no result";
  if (fs::exists(FailedPath(o.out, a))) {
    why = NoteText(FailedPath(o.out, a));
    if (!why.empty() && why.back() == '\n') why.pop_back();
    fs::remove(FailedPath(o.out, a));
  }
  ++*failed;
  std::fprintf(stderr, "\n%s: attempt %d failed, not stored: %s\n", o.out.c_str(), a, why.c_str());
  progress->SetTotal(o.episodes - summary->stored_before + *failed);
  progress->Done(label, "failed");
}

}  // namespace

int DefaultEpisodes(dataset::Embodiment embodiment) { return embodiment == dataset::Embodiment::kRobot ? 30 : 50; }

CollectSummary RunCollection(const CollectOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  const CollectOptions o = Resolved(options);
  const std::string scenario_path = eval::ScenarioPath(o.scenario);
  const scenarios::ScenarioSpec spec = CollectableScenario(o, scenario_path);

  ordered_json env;
  env["collection"] = Request(o, spec);
  env["episodes_requested"] = o.episodes;
  env["scenario_file"] = scenario_path;
  env["scenario_yaml"] = config::ReadTextFile(scenario_path);
  const std::string env_text = env.dump();

  const ResumePoint resume = ReadResumePoint(o, spec, env, scenario_path);
  CollectSummary summary;
  summary.stored_before = resume.stored;
  int attempts = resume.attempts, failed = resume.failed;
  summary.stored = summary.stored_before;
  if (summary.stored >= o.episodes) {
    summary.attempts = attempts;
    summary.failed = failed;
    return summary;
  }
  if (!fs::path(o.out).parent_path().empty()) fs::create_directories(fs::path(o.out).parent_path());
  fs::create_directories(PartsDir(o.out));
  // FILE.h5 is open only while the parent writes to it, never while a worker is forked: a
  // worker would inherit the open file and its lock, and one still dying after a kill would
  // keep the rerun from opening it. Created (with the request) before any worker runs, so a
  // killed run is recognised on resume.
  auto open_writer = [&] { return dataset::DatasetWriter(o.out, env_text, dataset::DatasetWriter::Mode::kAppend); };
  open_writer().Close();

  process::Progress progress(o.episodes - summary.stored);
  process::WorkerPool pool(o.jobs);
  std::map<int, bool> finished;  // attempt -> exited (its part or failure note is on disk)
  std::map<int, std::string> crashes;
  int next = attempts;  // next attempt to start
  auto label = [&](int a) {
    return spec.name + " seed " + std::to_string(spec.base_seed + kCollectionSeedOffset + static_cast<uint64_t>(a));
  };
  while (summary.stored < o.episodes) {
    // Start attempts while the ones not yet merged could still be too few.
    while (!pool.full() && summary.stored + (next - attempts) < o.episodes) {
      if (next >= o.max_attempts) break;
      const int a = next++;
      if (fs::exists(PartPath(o.out, a)) || fs::exists(FailedPath(o.out, a))) {
        finished[a] = true;  // a killed run finished it
        continue;
      }
      pool.Start(a, [&o, &spec, &env_text, a] { return RunAttempt(o, spec, env_text, a); });
    }
    if (!finished.count(attempts)) {
      if (pool.running() == 0)
        throw std::runtime_error(o.out + ": gave up after " + std::to_string(attempts) + " attempts (" +
                                 std::to_string(failed) + " failed); see the failures above");
      const process::WorkerExit e = pool.WaitOne();
      finished[e.job] = true;
      if (!e.exited_zero) crashes[e.job] = e.why;
      continue;
    }
    // Merge attempt `attempts`, the oldest not yet merged.
    const int a = attempts;
    finished.erase(a);
    dataset::DatasetWriter writer = open_writer();
    const auto crash = crashes.find(a);
    MergeAttempt(o, a, label(a), crash == crashes.end() ? nullptr : &crash->second, &writer, &summary, &failed,
                 &progress);
    ++attempts;
    writer.SetDataAttr("attempts", attempts);
    writer.SetDataAttr("failed_attempts", failed);
    writer.Close();
  }
  // Attempts started beyond the N-th success are not needed (an extension reruns them).
  pool.KillAll();
  std::error_code ec;
  fs::remove_all(PartsDir(o.out), ec);
  summary.attempts = attempts;
  summary.failed = failed;
  summary.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return summary;
}

}  // namespace tts::collect
