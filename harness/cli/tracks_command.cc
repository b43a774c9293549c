#include "harness/cli/tracks_command.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "common/config/data_path.h"
#include "controllers/tts/track/track_config.h"
#include "controllers/tts/track/track_model.h"
#include "harness/cli/cli_support.h"
#include "harness/cli/output_path.h"
#include "harness/episode/provenance.h"
#include "harness/learn/track_evaluation.h"
#include "harness/learn/track_examples.h"
#include "harness/learn/track_video.h"

namespace tts::cli {

namespace fs = std::filesystem;

namespace {

// A checkpoint the user named: one that cannot be read or is no track model is bad input (exit 2).
std::unique_ptr<track::TrackPredictor> LoadTrackModel(const std::string& path) {
  try {
    return track::TrackPredictor::Load(path);
  } catch (const std::runtime_error& e) {
    // LibTorch's own messages run over several lines (with a stack trace): keep the first.
    const std::string what = e.what();
    throw UsageError(what.substr(0, what.find('\n')));
  }
}

std::string ResolveDataFile(const std::string& file, const std::string& data_dir) {
  if (fs::path(file).is_absolute()) return file;
  return data_dir.empty() ? config::ResolveDataPath("data/" + file) : (fs::path(data_dir) / file).string();
}

}  // namespace

void RunTrainTrack(const std::string& config_path, const std::string& out, const std::string& data_dir,
                   int64_t stop_after, int max_demos) {
  const track::TrackConfig cfg = track::LoadTrackConfig(config_path);
  if (cfg.data.files.empty()) throw UsageError(config_path + ": key 'data.files' lists no dataset");
  std::vector<std::string> files;
  for (const auto& f : cfg.data.files) {
    files.push_back(ResolveDataFile(f, data_dir));
    RequireFile(files.back(), config_path + ": data.files");
  }
  const auto t0 = std::chrono::steady_clock::now();
  const learn::TrackTrainingData data = learn::LoadTrackTrainingData(files, cfg, max_demos);
  const double load_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (const auto& l : data.summary) std::cerr << "train: " << l << "\n";
  std::cerr << "train: " << data.train.size() << " training examples from " << data.train_demos << " demos, "
            << data.val.size() << " validation examples from " << data.val_demos << " demos (read in " << load_s
            << " s)\n";
  MakeDirectories(out);
  const std::string commit = episode::CurrentProvenance().commit;
  const auto r = track::TrainTrack(cfg, data.train, data.val, commit, out, stop_after);
  std::printf("%s: %s trained to step %lld (%s), %.1f samples/s, validation ADE %.3f px -> %s/%s.pt\n", out.c_str(),
              track::ModelName(cfg).c_str(), static_cast<long long>(r.steps), r.resumed ? "resumed" : "from scratch",
              r.samples_per_s, r.val_ade_px, out.c_str(), track::ModelName(cfg).c_str());
}

namespace {

struct TracksEvalArgs {
  std::string checkpoint;
  std::string language_checkpoint;
  std::vector<std::string> data;
  std::string out;
  int max_demos = 0;
};

// One row of the table: family, embodiment (human rows split into instructions the robot demos
// of the same family have, and those they lack), view.
struct RowKey {
  std::string family, group;
  int view = 0;
  bool operator<(const RowKey& o) const { return std::tie(family, group, view) < std::tie(o.family, o.group, o.view); }
};

struct RowScores {
  std::map<std::string, learn::TrackScore> by_method;
};

void RunTracksEval(const TracksEvalArgs& a) {
  track::SetTrackThreads(1);
  auto model = LoadTrackModel(a.checkpoint);
  if (model->meta().model != "track") {
    throw UsageError(a.checkpoint + ": --checkpoint must be a triplet-conditioned 'track' model, it is '" +
                     model->meta().model + "'");
  }
  std::unique_ptr<track::TrackPredictor> language;
  if (!a.language_checkpoint.empty()) {
    language = LoadTrackModel(a.language_checkpoint);
    if (language->meta().model != "track_language") {
      throw UsageError(a.language_checkpoint + ": --language-checkpoint must be a 'track_language' model, it is '" +
                       language->meta().model + "'");
    }
  }
  const track::TrackConfig& cfg = model->config();
  const int H = cfg.network.horizon;
  // Examples are extracted with the language model's config when there is one (it needs the
  // instruction); the triplet model ignores the instruction.
  track::TrackConfig extract = cfg;
  extract.network.conditioning = language ? track::Conditioning::kLanguage : track::Conditioning::kTriplet;
  extract.data.source = "gt";  // scored against the ground truth whatever the model trained on

  // Instructions of the robot demos per family, to tell novel human videos apart.
  std::map<std::string, std::set<std::string>> robot_instructions;
  std::vector<std::unique_ptr<dataset::DatasetReader>> readers;
  for (const auto& f : a.data) {
    RequireFile(f, "--data");
    readers.push_back(std::make_unique<dataset::DatasetReader>(f));
    for (const auto& d : readers.back()->demos()) {
      if (d.spec.embodiment == dataset::Embodiment::kRobot) {
        robot_instructions[learn::FamilyOf(d)].insert(learn::InstructionOf(*readers.back(), d));
      }
    }
  }
  std::map<RowKey, RowScores> rows;
  int demos = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (const auto& reader : readers) {
    int done = 0;
    for (const auto& d : reader->demos()) {
      if (learn::SplitOfDemo(d.index, static_cast<int>(reader->demos().size()), cfg.data) != learn::TrackSplit::kTest)
        continue;
      if (a.max_demos > 0 && done >= a.max_demos) break;
      ++done;
      ++demos;
      const std::string family = learn::FamilyOf(d);
      std::string group = dataset::ToString(d.spec.embodiment);
      if (d.spec.embodiment == dataset::Embodiment::kHuman) {
        const bool seen = robot_instructions[family].count(learn::InstructionOf(*reader, d)) > 0;
        group += seen ? " (robot's instruction)" : " (instruction robot demos lack)";
      }
      const auto examples = learn::ExtractTrackExamples(*reader, d, extract, 0);
      std::vector<const track::TrackInput*> inputs;
      for (const auto& e : examples) inputs.push_back(&e.input);
      std::vector<track::TrackOutput> pred, pred_lang;
      for (size_t b0 = 0; b0 < inputs.size(); b0 += 32) {
        const std::vector<const track::TrackInput*> chunk(inputs.begin() + b0,
                                                          inputs.begin() + std::min(inputs.size(), b0 + 32));
        for (auto& o : model->PredictBatch(chunk)) pred.push_back(std::move(o));
        if (language) {
          for (auto& o : language->PredictBatch(chunk)) pred_lang.push_back(std::move(o));
        }
      }
      for (size_t i = 0; i < examples.size(); ++i) {
        const auto zero = learn::ZeroMotion(examples[i], H);
        const auto cv = learn::ConstantVelocity(examples[i], H);
        for (int v = 0; v < track::kNumViews; ++v) {
          auto& r = rows[{family, group, v}].by_method;
          learn::ScoreView(examples[i], zero, v, &r["zero"]);
          learn::ScoreView(examples[i], cv, v, &r["const_vel"]);
          learn::ScoreView(examples[i], pred[i], v, &r["track"]);
          if (language) learn::ScoreView(examples[i], pred_lang[i], v, &r["language"]);
        }
      }
    }
    std::cerr << "tracks eval: " << reader->path() << ": " << done << " held-out demos\n";
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  MakeDirectories(a.out);
  const auto prov = episode::CurrentProvenance();
  std::ostringstream md;
  md << "# Track Predictor on held-out demos (ADE / FDE px at " << cfg.network.image_px << "x" << cfg.network.image_px
     << ", H = " << H << ")\n\n"
     << "Checkpoint `" << a.checkpoint << "` (data hash " << model->meta().data_hash << ", trained at "
     << model->meta().commit << ")";
  if (language) md << "; language-conditioned ATM `" << a.language_checkpoint << "`";
  md << ". Held-out: every " << cfg.data.test_every << "th demo of each file (index % " << cfg.data.test_every
     << " == " << cfg.data.test_every - 1 << "), " << demos << " demos, every " << cfg.data.stride
     << "th frame of each transition segment. Evaluated at " << prov.commit << " on " << prov.host << " in "
     << static_cast<int>(secs) << " s.\n\n"
     << "n = (point, step) pairs where ground truth sees the point (ADE); examples = input frames.\n\n"
     << "| family | demos | view | examples | n | ADE zero | ADE const-vel |" << (language ? " ADE language ATM |" : "")
     << " ADE track | track/zero | FDE zero | FDE track | vis. acc. zero | vis. acc. track |\n"
     << "|---|---|---|---|---|---|---|" << (language ? "---|" : "") << "---|---|---|---|---|---|\n";
  nlohmann::json js = nlohmann::json::array();
  std::ostringstream csv;
  csv << "family,group,view,examples,n,method,ade_px,fde_px,visibility_accuracy\n";
  char buf[512];
  for (const auto& [k, r] : rows) {
    const auto& z = r.by_method.at("zero");
    const auto& c = r.by_method.at("const_vel");
    const auto& t = r.by_method.at("track");
    md << "| " << k.family << " | " << k.group << " | " << track::kViewNames[k.view] << " | " << t.examples << " | "
       << t.n_displacement;
    std::snprintf(buf, sizeof buf, " | %.2f | %.2f |", z.ade(), c.ade());
    md << buf;
    if (language) {
      std::snprintf(buf, sizeof buf, " %.2f |", r.by_method.at("language").ade());
      md << buf;
    }
    std::snprintf(buf, sizeof buf, " %.2f | %.2f | %.2f | %.2f | %.3f | %.3f |\n", t.ade(),
                  z.ade() > 0 ? t.ade() / z.ade() : 0.0, z.fde(), t.fde(), z.visibility_accuracy(),
                  t.visibility_accuracy());
    md << buf;
    for (const auto& [m, s] : r.by_method) {
      std::snprintf(buf, sizeof buf, "%s,%s,%s,%lld,%lld,%s,%.4f,%.4f,%.4f\n", k.family.c_str(), k.group.c_str(),
                    track::kViewNames[k.view], static_cast<long long>(s.examples),
                    static_cast<long long>(s.n_displacement), m.c_str(), s.ade(), s.fde(), s.visibility_accuracy());
      csv << buf;
      js.push_back({{"family", k.family},
                    {"group", k.group},
                    {"view", track::kViewNames[k.view]},
                    {"method", m},
                    {"examples", s.examples},
                    {"n", s.n_displacement},
                    {"ade_px", s.ade()},
                    {"fde_px", s.fde()},
                    {"visibility_accuracy", s.visibility_accuracy()}});
    }
  }
  std::ofstream(fs::path(a.out) / "tracks_eval.md") << md.str();
  std::ofstream(fs::path(a.out) / "tracks_eval.csv") << csv.str();
  std::ofstream(fs::path(a.out) / "tracks_eval.json") << js.dump(1) << "\n";
  std::printf("%s", md.str().c_str());
}

}  // namespace

void AddTracksCommand(CLI::App& app) {
  CLI::App* tracks = app.add_subcommand("tracks", "The Track Predictor: evaluate it, look at it");
  tracks->require_subcommand(1);
  auto a = std::make_shared<TracksEvalArgs>();
  CLI::App* cmd = tracks->add_subcommand("eval", "ADE/FDE and visibility accuracy on held-out demos, with baselines");
  cmd->add_option("--checkpoint", a->checkpoint, "track checkpoint (track.pt)")->required();
  cmd->add_option("--language-checkpoint", a->language_checkpoint,
                  "the language-conditioned ATM baseline (track_language.pt)");
  cmd->add_option("--data", a->data, "datasets (.h5)")->required();
  cmd->add_option("--out", a->out, "directory for tracks_eval.md/.csv/.json")->required();
  cmd->add_option("--max-demos", a->max_demos, "at most this many held-out demos per file (0: all)")
      ->check(CLI::NonNegativeNumber);
  cmd->callback([a] {
    RequireFile(a->checkpoint, "--checkpoint");
    RequireOutputDirectory(a->out, "--out", {{a->checkpoint, "--checkpoint"}});
    RunTracksEval(*a);
  });

  struct ShowArgs {
    std::string checkpoint, data, demo, out, frames_dir;
  };
  auto s = std::make_shared<ShowArgs>();
  CLI::App* show =
      tracks->add_subcommand("show", "A demo's predicted tracks beside the ground truth, both views (mp4)");
  show->add_option("--checkpoint", s->checkpoint, "track checkpoint (track.pt or track_language.pt)")->required();
  show->add_option("--data", s->data, "dataset (.h5)")->required();
  show->add_option("--demo", s->demo, "demo: K or demo_K")->required();
  show->add_option("--out", s->out, "video file (.mp4)")->required();
  show->add_option("--frames-dir", s->frames_dir, "also write every 10th frame here as PNG");
  show->callback([s] {
    RequireFile(s->checkpoint, "--checkpoint");
    RequireFile(s->data, "--data");
    RequireOutputFile(s->out, "--out", {{s->data, "--data"}, {s->checkpoint, "--checkpoint"}});
    track::SetTrackThreads(1);
    auto model = LoadTrackModel(s->checkpoint);
    const auto r = learn::WriteTrackVideo(*model, s->data, s->demo, s->out, s->frames_dir);
    std::printf("%s: %d frames, %dx%d, model ADE over them %.2f px\n", s->out.c_str(), r.frames, r.width, r.height,
                r.mean_ade_px);
  });
}

}  // namespace tts::cli
