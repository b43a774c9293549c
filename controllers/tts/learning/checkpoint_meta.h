#pragma once
// What a checkpoint says about itself besides its weights: which model, the full config it was
// trained with, the hash of its training examples, the commit, where training stood, and the
// input shape the weights expect. Kept free of LibTorch so tools can read and compare it.

#include <cstdint>
#include <string>
#include <vector>

namespace tts::learning {

struct CheckpointMeta {
  std::string model;        // "ltp"
  std::string config_yaml;  // the full config text it was trained with
  std::string data_hash;    // hex FNV-1a of the training examples
  std::string commit;       // of the harness that trained it
  int64_t epoch = 0;        // epochs finished
  int64_t step = 0;         // optimizer steps taken in total
  int64_t steps_per_epoch = 0;
  // The shape the model's input takes, per item (e.g. {instance_feature_size, crop_channels,
  // crop_px}); a checkpoint is only loaded by a model of the same shape.
  std::vector<int64_t> input_shape;
};

std::string ToJson(const CheckpointMeta& meta);
// Throws std::runtime_error naming `source` and the key when the text is not such a JSON.
CheckpointMeta CheckpointMetaFromJson(const std::string& json, const std::string& source);

// Refuses (std::runtime_error naming `path`, the field, what was expected and what it holds) a
// checkpoint of another model, another input shape or, if `expected_config_yaml` is not empty,
// another config.
void RequireCompatible(const CheckpointMeta& stored, const std::string& model, const std::vector<int64_t>& input_shape,
                       const std::string& expected_config_yaml, const std::string& path);

// 64-bit FNV-1a, as 16 hex digits; Update folds more bytes into a running hash.
class Fnv1a {
 public:
  void Update(const void* data, size_t bytes);
  template <typename T>
  void UpdateVector(const std::vector<T>& v) {
    Update(v.data(), v.size() * sizeof(T));
  }
  std::string Hex() const;

 private:
  uint64_t h_ = 0xcbf29ce484222325ull;  // the 64-bit offset basis
};

}  // namespace tts::learning
