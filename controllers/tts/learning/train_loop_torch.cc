#include "controllers/tts/learning/train_loop_torch.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numeric>
#include <random>
#include <sstream>

namespace tts::learning {

namespace fs = std::filesystem;

void SaveCheckpoint(const std::string& path, torch::nn::Module& module, torch::optim::Optimizer* optimizer,
                    const CheckpointMeta& meta) {
  torch::serialize::OutputArchive archive;
  archive.write("meta_json", torch::IValue(ToJson(meta)));
  torch::serialize::OutputArchive weights;
  module.save(weights);
  archive.write("weights", weights);
  if (optimizer != nullptr) {
    torch::serialize::OutputArchive opt;
    optimizer->save(opt);
    archive.write("optimizer", opt);
  }
  const std::string tmp = path + ".tmp";
  archive.save_to(tmp);
  fs::rename(tmp, path);
}

namespace {
torch::serialize::InputArchive OpenArchive(const std::string& path) {
  if (!fs::exists(path)) throw std::runtime_error(path + ": no such checkpoint file");
  torch::serialize::InputArchive archive;
  try {
    archive.load_from(path);
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": not a readable checkpoint (" + std::string(e.what()).substr(0, 200) + ")");
  }
  return archive;
}
CheckpointMeta MetaOf(torch::serialize::InputArchive& archive, const std::string& path) {
  torch::IValue v;
  if (!archive.try_read("meta_json", v) || !v.isString()) {
    throw std::runtime_error(path + ": checkpoint has no 'meta_json' entry");
  }
  return CheckpointMetaFromJson(v.toStringRef(), path);
}
}  // namespace

CheckpointMeta ReadCheckpointMeta(const std::string& path) {
  auto archive = OpenArchive(path);
  return MetaOf(archive, path);
}

void LoadCheckpoint(const std::string& path, torch::nn::Module& module, torch::optim::Optimizer* optimizer) {
  auto archive = OpenArchive(path);
  torch::serialize::InputArchive weights;
  if (!archive.try_read("weights", weights)) throw std::runtime_error(path + ": checkpoint has no 'weights'");
  try {
    module.load(weights);
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": weights do not fit the model (" + std::string(e.what()).substr(0, 300) + ")");
  }
  if (optimizer != nullptr) {
    torch::serialize::InputArchive opt;
    if (archive.try_read("optimizer", opt)) optimizer->load(opt);
  }
}

namespace {

const char* kCsvHeader = "step,epoch,train_loss,samples_per_s,val_loss,val_accuracy";

// Keeps the rows of curves.csv up to `last_step` (and drops a torn last line).
void TruncateCurves(const std::string& csv, int64_t last_step) {
  std::vector<std::string> keep;
  {
    std::ifstream in(csv);
    std::string line;
    while (std::getline(in, line)) {
      if (line == kCsvHeader) continue;
      const size_t comma = line.find(',');
      if (comma == std::string::npos || std::count(line.begin(), line.end(), ',') != 5) continue;
      try {
        if (std::stoll(line.substr(0, comma)) <= last_step) keep.push_back(line);
      } catch (...) {
      }
    }
  }
  std::ofstream out(csv, std::ios::trunc);
  out << kCsvHeader << "\n";
  for (const auto& l : keep) out << l << "\n";
}

std::string Eta(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const int s = static_cast<int>(seconds);
  char buf[32];
  if (s >= 3600) {
    std::snprintf(buf, sizeof buf, "%dh%02dm", s / 3600, s / 60 % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%dm%02ds", s / 60, s % 60);
  }
  return buf;
}

std::vector<int64_t> EpochOrder(int64_t n, uint64_t seed, int64_t epoch) {
  std::vector<int64_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::mt19937_64 rng(seed * 1000003ull + static_cast<uint64_t>(epoch));
  std::shuffle(order.begin(), order.end(), rng);
  return order;
}

}  // namespace

TrainSummary RunTraining(TrainTask& task, const TrainOptions& o, CheckpointMeta meta, const std::string& out_dir,
                         int64_t stop_after_steps) {
  torch::set_num_threads(o.threads);
  fs::create_directories(out_dir);
  const std::string ckpt = (fs::path(out_dir) / "checkpoint.pt").string();
  const std::string csv = (fs::path(out_dir) / "curves.csv").string();
  const int64_t n = task.num_train();
  if (n <= 0) throw std::runtime_error("training: no training examples");
  const int64_t steps_per_epoch = (n + o.batch_size - 1) / o.batch_size;
  meta.steps_per_epoch = steps_per_epoch;

  torch::optim::Adam optimizer(task.module().parameters(),
                               torch::optim::AdamOptions(o.learning_rate).weight_decay(o.weight_decay));
  TrainSummary summary;
  int64_t step = 0;
  if (fs::exists(ckpt)) {
    const CheckpointMeta stored = ReadCheckpointMeta(ckpt);
    RequireCompatible(stored, meta.model, meta.input_shape, meta.config_yaml, ckpt);
    if (stored.data_hash != meta.data_hash) {
      throw std::runtime_error(ckpt + ": checkpoint was trained on other data (data_hash " + stored.data_hash +
                               ", now " + meta.data_hash + "); use a new --out to start afresh");
    }
    LoadCheckpoint(ckpt, task.module(), &optimizer);
    step = stored.step;
    summary.resumed = true;
    TruncateCurves(csv, step);
    std::cerr << "train: resuming " << meta.model << " at step " << step << " (epoch " << step / steps_per_epoch + 1
              << ")\n";
  } else {
    std::ofstream(csv, std::ios::trunc) << kCsvHeader << "\n";
  }
  std::ofstream curves(csv, std::ios::app);
  const int64_t total_steps = steps_per_epoch * o.epochs;

  const auto t0 = std::chrono::steady_clock::now();
  int64_t samples_this_run = 0;
  double loss_sum = 0;
  int loss_count = 0;
  auto save = [&](int64_t at_step) {
    meta.step = at_step;
    meta.epoch = at_step / steps_per_epoch;
    SaveCheckpoint(ckpt, task.module(), &optimizer, meta);
  };
  while (step < total_steps) {
    const int64_t epoch = step / steps_per_epoch;
    const int64_t in_epoch = step % steps_per_epoch;
    const auto order = EpochOrder(n, o.seed, epoch);
    const int64_t b0 = in_epoch * o.batch_size;
    const std::vector<int64_t> batch(order.begin() + b0, order.begin() + std::min<int64_t>(n, b0 + o.batch_size));

    torch::manual_seed(o.seed * 7919ull + static_cast<uint64_t>(step));
    task.module().train();
    optimizer.zero_grad();
    torch::Tensor loss = task.Loss(batch);
    loss.backward();
    optimizer.step();
    ++step;
    ++summary.steps_this_run;
    samples_this_run += static_cast<int64_t>(batch.size());
    loss_sum += loss.item<double>();
    ++loss_count;

    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double sps = samples_this_run / std::max(elapsed, 1e-9);
    const bool epoch_end = step % steps_per_epoch == 0;
    if (step % o.log_every == 0 || epoch_end) {
      std::map<std::string, double> val;
      if (epoch_end) {
        task.module().eval();
        torch::NoGradGuard no_grad;
        val = task.Validate();
        summary.final_validation = val;
      }
      const double mean_loss = loss_sum / std::max(loss_count, 1);
      const double eta = (total_steps - step) * elapsed / std::max<int64_t>(summary.steps_this_run, 1);
      char line[256];
      std::snprintf(line, sizeof line, "epoch %lld/%d step %lld/%lld loss %.4f %.1f samples/s ETA %s",
                    static_cast<long long>(epoch + 1), o.epochs, static_cast<long long>(step),
                    static_cast<long long>(total_steps), mean_loss, sps, Eta(eta).c_str());
      std::cerr << line;
      if (epoch_end) {
        for (const auto& [k, v] : val) std::cerr << " " << k << " " << v;
      }
      std::cerr << "\n";
      curves << step << "," << epoch + 1 << "," << mean_loss << "," << sps << ",";
      if (epoch_end)
        // A model without an accuracy leaves the column empty (not 0: an empty plot, not a wrong one).
        curves << val["val_loss"] << "," << (val.count("val_accuracy") ? std::to_string(val["val_accuracy"]) : "");
      else
        curves << ",";
      curves << "\n";
      curves.flush();
      loss_sum = 0;
      loss_count = 0;
    }
    if (step % o.checkpoint_every == 0 || epoch_end) save(step);
    if (stop_after_steps > 0 && summary.steps_this_run >= stop_after_steps) break;
  }
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  summary.steps = step;
  summary.samples_per_s = samples_this_run / std::max(elapsed, 1e-9);
  if (step > 0 && (step % o.checkpoint_every != 0 && step % steps_per_epoch != 0)) save(step);
  return summary;
}

bool PlotCurves(const std::string& out_dir) {
  const std::string csv = (fs::path(out_dir) / "curves.csv").string();
  const std::string png = (fs::path(out_dir) / "curves.png").string();
  const std::string gp = (fs::path(out_dir) / "curves.gp").string();
  {
    std::ofstream s(gp);
    s << "set datafile separator ','\n"
         "set terminal pngcairo size 900,500 noenhanced\n"
         "set output '"
      << png
      << "'\n"
         "set key autotitle columnhead\n"
         "set xlabel 'step'\nset ylabel 'loss'\nset y2label 'validation accuracy'\n"
         "set y2range [0:1]\nset ytics nomirror\nset y2tics\nset grid\n"
         "plot '"
      << csv
      << "' using 1:3 with lines title 'train loss', "
         "'' using 1:($5 == $5 ? $5 : NaN) with linespoints title 'val loss', "
         "'' using 1:($6 == $6 ? $6 : NaN) axes x1y2 with linespoints title 'val accuracy'\n";
  }
  const int rc = std::system(("gnuplot '" + gp + "' 2>&1").c_str());
  if (rc != 0) {
    std::cerr << "train: gnuplot failed or is not installed (exit " << rc << "); curves are in " << csv << "\n";
    return false;
  }
  return true;
}

void WriteTrainedModel(const std::string& out_dir, const std::string& model, torch::nn::Module& module) {
  const std::filesystem::path dir(out_dir);
  const CheckpointMeta stored = ReadCheckpointMeta((dir / "checkpoint.pt").string());
  SaveCheckpoint((dir / (model + ".pt")).string(), module, nullptr, stored);
  PlotCurves(out_dir);
}

double FinalValidation(const TrainSummary& summary, const std::string& key) {
  const auto it = summary.final_validation.find(key);
  return it == summary.final_validation.end() ? 0.0 : it->second;
}

int64_t CountParameters(const torch::nn::Module& module) {
  int64_t k = 0;
  for (const auto& p : module.parameters()) k += p.numel();
  return k;
}

torch::Tensor ShiftImage(const torch::Tensor& x, int64_t du, int64_t dv) {
  auto y = torch::zeros_like(x);
  const int64_t P = x.size(1);
  const int64_t rs = std::max<int64_t>(0, dv), re = P + std::min<int64_t>(0, dv);
  const int64_t cs = std::max<int64_t>(0, du), ce = P + std::min<int64_t>(0, du);
  y.slice(1, rs, re).slice(2, cs, ce).copy_(x.slice(1, rs - dv, re - dv).slice(2, cs - du, ce - du));
  return y;
}

}  // namespace tts::learning
