#include "harness/cli/train_command.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <utility>

#include <nlohmann/json.hpp>

#include "common/config/data_path.h"
#include "common/config/yaml_config.h"
#include "common/relations/vocabulary.h"
#include "controllers/tts/policy/policy_config.h"
#include "controllers/tts/policy/policy_model.h"
#include "controllers/tts/relation/ltp_config.h"
#include "controllers/tts/relation/ltp_model.h"
#include "controllers/tts/relation/relation_monitor.h"
#include "controllers/tts/relation/verifier_model.h"
#include "harness/cli/cli_support.h"
#include "harness/cli/output_path.h"
#include "harness/cli/tracks_command.h"
#include "harness/episode/provenance.h"
#include "harness/inspect/graph_dot.h"
#include "harness/learn/ltp_evaluation.h"
#include "harness/learn/ltp_examples.h"
#include "harness/learn/monitor_evaluation.h"
#include "harness/learn/policy_examples.h"
#include "harness/learn/temporal_graph.h"
#include "harness/learn/verifier_examples.h"
#include "metrics/table2.h"

namespace tts::cli {
namespace {

namespace fs = std::filesystem;

// A config's data file: absolute as given, else under --data-dir (default: data/ under the data root,
// where scripts/collect.sh writes).
std::string ResolveData(const std::string& file, const std::string& data_dir) {
  if (fs::path(file).is_absolute()) return file;
  return data_dir.empty() ? config::ResolveDataPath("data/" + file) : (fs::path(data_dir) / file).string();
}

struct TrainArgs {
  std::string model;
  std::string config;
  std::string out;
  std::string data_dir;
  int64_t stop_after = 0;
  int max_demos = 0;
};

// The config's data.files, resolved against --data-dir (default: data/), each checked.
std::vector<std::string> DataFiles(const std::vector<std::string>& listed, const TrainArgs& a) {
  if (listed.empty()) throw UsageError(a.config + ": key 'data.files' lists no dataset");
  std::vector<std::string> files;
  for (const auto& f : listed) {
    files.push_back(ResolveData(f, a.data_dir));
    RequireFile(files.back(), a.config + ": data.files");
  }
  return files;
}

// Reads the training data with `load`, saying on stderr what was read and how long it took.
template <class Load>
auto ReadTrainingData(Load load, const char* examples) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto data = load();
  const double load_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (const auto& l : data.summary) std::cerr << "train: " << l << "\n";
  std::cerr << "train: " << data.train.size() << " training " << examples << " from " << data.train_demos << " demos, "
            << data.val.size() << " validation " << examples << " from " << data.val_demos << " demos (read in "
            << load_s << " s)\n";
  return data;
}

template <class Result>
void PrintTrained(const std::string& out, const char* model, const Result& r) {
  std::printf("%s: %s trained to step %lld (%s), %.1f samples/s, validation accuracy %.4f -> %s/%s.pt\n", out.c_str(),
              model, static_cast<long long>(r.steps), r.resumed ? "resumed" : "from scratch", r.samples_per_s,
              r.val_accuracy, out.c_str(), model);
}

void RunTrainLtp(const TrainArgs& a) {
  const relation::LtpConfig cfg = relation::LoadLtpConfig(a.config);
  const std::vector<std::string> files = DataFiles(cfg.data.files, a);
  const auto data =
      ReadTrainingData([&] { return learn::LoadTrainingData(files, cfg.data, cfg.features); }, "examples");
  MakeDirectories(a.out);
  const std::string commit = episode::CurrentProvenance().commit;
  PrintTrained(a.out, "ltp", relation::TrainLtp(cfg, data.train, data.val, commit, a.out, a.stop_after));
}

void RunTrainVerifier(const TrainArgs& a) {
  const relation::VerifierConfig cfg = relation::LoadVerifierConfig(a.config);
  const std::vector<std::string> files = DataFiles(cfg.data.files, a);
  const auto data =
      ReadTrainingData([&] { return learn::LoadVerifierTrainingData(files, cfg.data, cfg.features); }, "pairs");
  MakeDirectories(a.out);
  const std::string commit = episode::CurrentProvenance().commit;
  PrintTrained(a.out, "verifier", relation::TrainVerifier(cfg, data.train, data.val, commit, a.out, a.stop_after));
}

void RunTrainPolicy(const TrainArgs& a) {
  const policy::PolicyConfig cfg = policy::LoadPolicyConfig(a.config);
  const std::vector<std::string> files = DataFiles(cfg.data.files, a);
  relation::SetNumThreads(cfg.training.threads);
  const auto data =
      ReadTrainingData([&] { return learn::LoadPolicyTrainingData(cfg, files, a.max_demos); }, "examples");
  if (data.label_frames > 0)
    std::cerr << "train: subgoal labels from the relation predictor agree with the true ones on "
              << data.label_frames_agree << " of " << data.label_frames << " frames ("
              << 100.0 * data.label_frames_agree / data.label_frames << "%)\n";
  if (!data.estimate_xy_error_m.empty()) {
    // The median and the 90th percentile, scaled.
    const auto quantiles = [](std::vector<double> v, double scale) {
      std::sort(v.begin(), v.end());
      return std::pair{scale * v[v.size() / 2], scale * v[v.size() * 9 / 10]};
    };
    const auto [xy50, xy90] = quantiles(data.estimate_xy_error_m, 1000);
    const auto [yaw50, yaw90] = quantiles(data.estimate_yaw_error_rad, 180 / M_PI);
    std::cerr << "train: x's estimated top centre is " << xy50 << " mm (median; 90th percentile " << xy90
              << " mm) from its true position in xy, over " << data.estimate_xy_error_m.size() << " examples\n"
              << "train: the yaw of its sides is " << yaw50 << " degrees (median; 90th percentile " << yaw90
              << ") from its true yaw, modulo 90 degrees\n";
  }
  if (data.train.empty()) throw UsageError(a.config + ": no training examples (data.files: no robot demos?)");
  MakeDirectories(a.out);
  const std::string commit = episode::CurrentProvenance().commit;
  const auto r = policy::TrainPolicy(cfg, data.train, data.val, policy::HashPolicyExamples(data.train, data.val),
                                     commit, a.out, a.stop_after);
  std::printf("%s: policy trained to step %lld (%s), %.1f samples/s, validation loss %.4f, first-step position "
              "error %.4f m -> %s/policy.pt\n",
              a.out.c_str(), static_cast<long long>(r.steps), r.resumed ? "resumed" : "from scratch", r.samples_per_s,
              r.val_loss, r.val_position_error_m, a.out.c_str());
}

struct EvalArgs {
  std::string checkpoint;
  std::string verifier;
  std::vector<std::string> modes;
  int cascade_window = 1;
  bool verifier_corrects = false;
  double doubt_probability = 0;
  double verifier_call_s = -1;
  std::vector<std::string> data;
  std::string out;
  learn::LtpEvalOptions options;
  int threads = 1;
};

struct GraphArgs {
  std::string checkpoint;
  std::vector<std::string> data;
  std::string out;
  bool with_gripper = false;
  learn::LtpEvalOptions options;
};

// DIR/NAME.json, .dot and, through Graphviz's dot, .png.
void WriteGraph(const inspect::TransitionGraph& g, const fs::path& dir, const std::string& name,
                const std::string& title) {
  std::ofstream(dir / (name + ".json")) << learn::GraphJson(g) << "\n";
  inspect::DotOptions o;
  o.title = title;
  const fs::path dot = dir / (name + ".dot"), png = dir / (name + ".png");
  {
    std::ofstream out(dot);
    inspect::WriteDot(g, out, o);
  }
  const std::string cmd = "dot -Tpng '" + dot.string() + "' -o '" + png.string() + "' 2>/dev/null";
  if (std::system(cmd.c_str()) != 0) std::cerr << "graph: Graphviz's dot failed or is missing; " << dot << " written\n";
}

}  // namespace

void AddGraphCommand(CLI::App& app) {
  CLI::App* graph = app.add_subcommand("graph", "The temporal graph of TTS's planner");
  graph->require_subcommand(1);
  auto a = std::make_shared<GraphArgs>();
  CLI::App* cmd = graph->add_subcommand(
      "build",
      "Build the temporal graph of each dataset from the LTP's perceived changes (JSON, DOT, PNG), "
      "and compare it with the graph of the true labels");
  cmd->add_option("--checkpoint", a->checkpoint, "LTP checkpoint (ltp.pt)")->required();
  cmd->add_option("--data", a->data, "datasets (.h5), e.g. the human videos of each family")->required();
  cmd->add_option("--out", a->out, "output directory")->required();
  cmd->add_flag("--with-gripper", a->with_gripper, "keep the gripper's own transitions");
  cmd->add_option("--check-every", a->options.check_every, "frames between checks")->capture_default_str();
  cmd->add_option("--window", a->options.flag_window, "checks the windowed argmax needs")->capture_default_str();
  cmd->add_option("--max-demos", a->options.max_demos_per_file, "first demos per file (0: all)")->capture_default_str();
  cmd->callback([a] {
    RequireFile(a->checkpoint, "--checkpoint");
    for (const auto& f : a->data) RequireFile(f, "--data");
    RequireOutputDirectory(a->out, "--out", {{a->checkpoint, "--checkpoint"}});
    relation::SetNumThreads(1);
    auto ltp = relation::LtpPredictor::Load(a->checkpoint);
    MakeDirectories(a->out);
    inspect::GraphFilter filter;
    filter.drop_gripper = !a->with_gripper;
    std::ofstream md(fs::path(a->out) / "graph_agreement.md");
    md << "# Temporal graphs from perceived changes vs from the true labels\n\n"
       << "LTP checkpoint `" << a->checkpoint << "` (data hash " << ltp->meta().data_hash << "), check every "
       << a->options.check_every << " frames, window " << a->options.flag_window << "; gripper transitions "
       << (a->with_gripper ? "kept" : "left out") << ". Edges compared by their end triplets.\n\n"
       << "| data | demos | nodes perceived / true / common | edges perceived / true / common | edge precision | "
          "edge recall |\n|---|---|---|---|---|---|\n";
    for (const auto& file : a->data) {
      const auto g = learn::BuildPerceivedGraph(*ltp, file, a->options, filter);
      const auto agr = learn::CompareGraphs(g.perceived, g.truth);
      const std::string stem = fs::path(file).stem().string();
      WriteGraph(g.perceived, a->out, stem + "_perceived",
                 stem + ": from the LTP's flags, " + std::to_string(g.demos) + " demos");
      WriteGraph(g.truth, a->out, stem + "_true",
                 stem + ": from the true labels, " + std::to_string(g.demos) + " demos");
      char line[512];
      std::snprintf(line, sizeof line, "| %s | %d | %d / %d / %d | %d / %d / %d | %.3f | %.3f |\n", stem.c_str(),
                    g.demos, agr.perceived_nodes, agr.true_nodes, agr.common_nodes, agr.perceived_edges, agr.true_edges,
                    agr.common_edges, agr.edge_precision(), agr.edge_recall());
      md << line;
      std::printf("%s", line);
    }
  });
}

void AddTrainCommand(CLI::App& app) {
  auto a = std::make_shared<TrainArgs>();
  CLI::App* cmd = app.add_subcommand("train", "Train a learned model of the TTS stack (resumable: rerun after a kill)");
  cmd->add_option("model", a->model, "model: ltp, verifier, track, policy")
      ->required()
      ->check(CLI::IsMember({"ltp", "verifier", "track", "policy"}));
  cmd->add_option("--config", a->config, "model config (YAML), e.g. controllers/configs/ltp.yaml")->required();
  cmd->add_option("--out", a->out, "output directory (checkpoint, curves); rerun with the same to resume")->required();
  cmd->add_option("--data-dir", a->data_dir,
                  "directory of the config's relative data files (default: data/ of the source tree)");
  cmd->add_option("--stop-after", a->stop_after, "stop after this many steps of this run (then rerun to resume)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--max-demos", a->max_demos, "track, policy: at most this many demos per file (0: all)")
      ->check(CLI::NonNegativeNumber);
  cmd->callback([a] {
    RequireFile(a->config, "--config");
    RequireOutputDirectory(a->out, "--out", {{a->config, "--config"}});
    if (a->model == "ltp") RunTrainLtp(*a);
    if (a->model == "verifier") RunTrainVerifier(*a);
    if (a->model == "track") RunTrainTrack(a->config, a->out, a->data_dir, a->stop_after, a->max_demos);
    if (a->model == "policy") RunTrainPolicy(*a);
  });
}

void AddRelationCommand(CLI::App& app) {
  CLI::App* rel = app.add_subcommand("relation", "The relation predictor: evaluate it (Table II)");
  rel->require_subcommand(1);
  auto a = std::make_shared<EvalArgs>();
  CLI::App* cmd = rel->add_subcommand(
      "eval",
      "Table II on the held-out (non-annotated) demos: only_ltp alone writes table2_only_ltp.md/.csv (the raw "
      "argmax, as before); with --mode only_verifier / cascade every mode runs through the relation monitor and "
      "writes table2.md/.csv/.json");
  cmd->add_option("--checkpoint", a->checkpoint, "LTP checkpoint (ltp.pt)")->required();
  cmd->add_option("--verifier", a->verifier, "verifier checkpoint (verifier.pt), for only_verifier and cascade");
  cmd->add_option("--mode", a->modes, "modes: only_ltp, only_verifier, cascade (repeatable; default only_ltp)")
      ->check(CLI::IsMember({"only_ltp", "only_verifier", "cascade"}));
  cmd->add_option("--data", a->data, "datasets (.h5)")->required();
  cmd->add_option("--out", a->out, "output directory")->required();
  cmd->add_option("--check-every", a->options.check_every, "frames between checks")->capture_default_str();
  cmd->add_option("--window", a->options.flag_window, "checks the windowed argmax needs (only_ltp)")
      ->capture_default_str();
  cmd->add_option("--cascade-window", a->cascade_window, "checks the cascade's windowed argmax needs")
      ->capture_default_str();
  cmd->add_flag("--verifier-corrects", a->verifier_corrects,
                "cascade: a verifier answer that is neither the flag's old nor new relation becomes the change "
                "(default: the flag is rejected)");
  cmd->add_option("--doubt", a->doubt_probability,
                  "cascade: also ask the verifier when the LTP's probability of a pair's current relation falls "
                  "below this (0: off)")
      ->capture_default_str();
  cmd->add_option("--verifier-call-s", a->verifier_call_s,
                  "modelled sim time of one verifier call (default: the verifier config's modelled_call_s)");
  cmd->add_option("--max-demos", a->options.max_demos_per_file, "held-out demos per file (0: all)")
      ->capture_default_str();
  cmd->add_option("--late-s", a->options.late_s, "a change counts as detected up to this long after it")
      ->capture_default_str();
  cmd->add_option("--threads", a->threads, "LibTorch threads")->capture_default_str();
  cmd->callback([a] {
    RequireFile(a->checkpoint, "--checkpoint");
    for (const auto& f : a->data) RequireFile(f, "--data");
    RequireOutputDirectory(a->out, "--out", {{a->checkpoint, "--checkpoint"}});
    if (a->options.check_every < 1) throw UsageError("--check-every: must be >= 1");
    if (a->options.flag_window < 1) throw UsageError("--window: must be >= 1");
    if (!(a->options.late_s >= 0)) throw UsageError("--late-s: must be >= 0");
    if (a->cascade_window < 1) throw UsageError("--cascade-window: must be >= 1");
    if (a->modes.empty()) a->modes = {"only_ltp"};
    const bool monitors = !(a->modes.size() == 1 && a->modes[0] == "only_ltp");
    if (monitors && a->verifier.empty()) throw UsageError("--verifier: needed for modes only_verifier and cascade");
    relation::SetNumThreads(a->threads);
    std::shared_ptr<relation::LtpPredictor> ltp = relation::LtpPredictor::Load(a->checkpoint);
    std::shared_ptr<relation::LearnedVerifier> verifier;
    if (monitors) {
      RequireFile(a->verifier, "--verifier");
      verifier = relation::LearnedVerifier::Load(a->verifier);
      if (a->verifier_call_s >= 0) verifier->set_modelled_call_s(a->verifier_call_s);
    }
    std::vector<metrics::Table2Row> rows;
    std::vector<std::unique_ptr<relation::RelationMonitor>> owned;
    if (monitors) {
      std::vector<relation::RelationMonitor*> list;
      for (const auto& m : a->modes) {
        if (m == "only_ltp") owned.push_back(relation::MakeLtpMonitor(ltp, a->options.flag_window));
        if (m == "only_verifier") owned.push_back(relation::MakeVerifierMonitor(verifier));
        if (m == "cascade") {
          relation::CascadeOptions co;
          co.flag_window = a->cascade_window;
          co.verifier_corrects = a->verifier_corrects;
          co.doubt_probability = a->doubt_probability;
          owned.push_back(relation::MakeCascadeMonitor(ltp, verifier, co));
        }
        list.push_back(owned.back().get());
      }
      rows = learn::EvaluateMonitors(list, a->data, a->options);
    } else {
      rows = learn::EvaluateLtp(*ltp, a->data, a->options);
    }
    MakeDirectories(a->out);
    const auto prov = episode::CurrentProvenance();
    std::string modes;
    for (const auto& m : a->modes) modes += (modes.empty() ? "" : ", ") + m;
    std::vector<std::string> header = {
        "# Table II — relation predictor (" + modes + "), on held-out demos",
        "",
        std::string(a->options.max_demos_per_file > 0
                        ? "Held-out: the first " + std::to_string(a->options.max_demos_per_file) +
                              " demos without @annotated of each file (never trained on). "
                        : "Held-out: every demo without @annotated (never trained on). ") +
            "Perception: the stand-in "
            "(renderer instance masks with their nouns, no degradation). Check every " +
            std::to_string(a->options.check_every) + " frames; only_ltp: windowed argmax over " +
            std::to_string(a->options.flag_window) + " checks" +
            (monitors ? "; cascade: windowed argmax over " + std::to_string(a->cascade_window) +
                            " checks, each flag confirmed or rejected by the verifier" +
                            std::string(a->verifier_corrects ? " (or corrected to its answer)" : "") +
                            (a->doubt_probability > 0
                                 ? "; the verifier is also asked when the LTP's probability of the current relation "
                                   "falls below " +
                                       std::to_string(a->doubt_probability)
                                 : std::string()) +
                            "; only_verifier: the verifier "
                            "on every perceived pair at every check"
                      : std::string()) +
            ". A change counts as detected by an accepted change of the same "
            "pair and relation from 0.5 s before to " +
            [&] {
              char b[32];
              std::snprintf(b, sizeof b, "%g", a->options.late_s);
              return std::string(b);
            }() +
            " s after it.",
        "",
        "LTP: `" + a->checkpoint + "` (data hash " + ltp->meta().data_hash + ", trained at " + ltp->meta().commit +
            ")." +
            (verifier ? " Verifier: the learned stand-in `" + a->verifier + "` (data hash " +
                            verifier->meta().data_hash + ", trained at " + verifier->meta().commit +
                            "); a call is modelled as " + std::to_string(verifier->modelled_call_s()) +
                            " s of sim time (controllers/tts/relation/verifier_config.h says why)."
                      : std::string()) +
            " Evaluated at " + prov.commit + " on " + prov.host + " (" + prov.cpu + "), " + prov.start_time_utc +
            ". Compute per check (measured, " + std::to_string(a->threads) + " thread(s)): " +
            (monitors ? "features + models, perception excluded" : "perception + features + LTP") + ".",
        "",
        "Data: " +
            [&] {
              std::string s;
              for (const auto& f : a->data) s += (s.empty() ? "" : ", ") + fs::path(f).filename().string();
              return s;
            }()};
    const std::string stem = monitors ? "table2" : "table2_only_ltp";
    std::ofstream md(fs::path(a->out) / (stem + ".md"));
    metrics::WriteTable2Markdown(rows, header, md, relations::Vocabulary());
    std::ofstream csv(fs::path(a->out) / (stem + ".csv"));
    metrics::WriteTable2Csv(rows, csv);
    std::ofstream json(fs::path(a->out) / (stem + ".json"));
    json << metrics::Table2ToJson(rows, header) << "\n";
    metrics::WriteTable2Markdown(rows, {}, std::cout, relations::Vocabulary());
  });
}

}  // namespace tts::cli
