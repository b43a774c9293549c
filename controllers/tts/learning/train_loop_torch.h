#pragma once
// The training loop every model's `tts train` runs (LibTorch: include only from *_torch.cc).
//
// Resuming: OUT/checkpoint.pt holds the weights, the optimizer's state and the metadata
// (CheckpointMeta: config, data hash, commit, epoch and step). It is written every
// checkpoint_every steps and at each epoch's end to a temporary file and renamed, so a kill -9
// leaves the previous one intact. A rerun with the same config continues after its step:
// the batch order of an epoch is a fixed shuffle from (seed, epoch) and every step reseeds
// LibTorch's generator from (seed, step), so the resumed run takes exactly the steps the
// killed one had not finished, nothing lost or repeated; curve rows after the checkpoint's
// step are dropped and written again. Deterministic for a given seed and thread count (CPU
// kernels are deterministic per thread count; another count changes the sums' order).

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <torch/torch.h>

#include "controllers/tts/learning/checkpoint_meta.h"
#include "controllers/tts/learning/train_options.h"

namespace tts::learning {

// What the loop trains: a module, the loss of a batch, and a validation pass.
class TrainTask {
 public:
  virtual ~TrainTask() = default;
  virtual torch::nn::Module& module() = 0;
  virtual int64_t num_train() const = 0;
  // Items per sample counted for the samples/s figure (1: an example is a sample).
  virtual torch::Tensor Loss(const std::vector<int64_t>& batch) = 0;  // called in train mode
  // Validation metrics, e.g. {"val_loss", "val_accuracy"}; called in eval mode, no grad.
  virtual std::map<std::string, double> Validate() = 0;
};

struct TrainSummary {
  int64_t steps = 0;  // in total, including those of an earlier (killed) run
  int64_t steps_this_run = 0;
  double samples_per_s = 0;  // of this run's steps
  std::map<std::string, double> final_validation;
  bool resumed = false;
};

// Trains `task` under `options`, checkpointing into out_dir (created). `meta` carries model,
// config_yaml, data_hash, commit and input_shape; the loop fills in epoch/step. An existing
// checkpoint in out_dir of another model, shape or config is refused (std::runtime_error).
// `stop_after_steps` > 0 ends the run after that many steps of this run (for tests).
TrainSummary RunTraining(TrainTask& task, const TrainOptions& options, CheckpointMeta meta, const std::string& out_dir,
                         int64_t stop_after_steps = 0);

// Weights (+ optimizer state when given) and metadata into `path`, atomically (tmp + rename).
void SaveCheckpoint(const std::string& path, torch::nn::Module& module, torch::optim::Optimizer* optimizer,
                    const CheckpointMeta& meta);
// Only the metadata of a checkpoint file; throws std::runtime_error naming the file.
CheckpointMeta ReadCheckpointMeta(const std::string& path);
// Loads weights (and optimizer state when given and stored) after RequireCompatible().
void LoadCheckpoint(const std::string& path, torch::nn::Module& module, torch::optim::Optimizer* optimizer);

// Writes OUT/curves.png from OUT/curves.csv with gnuplot; returns false (and says why on
// stderr) if gnuplot is not installed or fails.
bool PlotCurves(const std::string& out_dir);

// After RunTraining: OUT/<model>.pt with the weights of `module` and the metadata of
// OUT/checkpoint.pt but no optimizer state (what a controller loads), and the curves' plot.
void WriteTrainedModel(const std::string& out_dir, const std::string& model, torch::nn::Module& module);

// A validation figure of the last epoch, 0 if the run had none.
double FinalValidation(const TrainSummary& summary, const std::string& key);

// A [C,P,P] image (rows dim 1, columns dim 2) shifted by du columns and dv rows; vacated pixels
// are 0. The shift augmentation of the image models.
torch::Tensor ShiftImage(const torch::Tensor& x, int64_t du, int64_t dv);

// The number of trainable values of a module.
int64_t CountParameters(const torch::nn::Module& module);

}  // namespace tts::learning
