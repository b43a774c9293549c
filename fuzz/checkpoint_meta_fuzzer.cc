// libFuzzer target: a checkpoint's stored metadata (the "meta_json" entry of a .pt archive) ->
// CheckpointMeta (learning::CheckpointMetaFromJson), the LibTorch-free part of loading a
// checkpoint, then the compatibility check every model load makes. A refusal is a
// std::runtime_error; anything else is a finding, and so is metadata that does not survive
// its own round trip through ToJson.

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "controllers/tts/learning/checkpoint_meta.h"

namespace {

using tts::learning::CheckpointMeta;

bool Same(const CheckpointMeta& a, const CheckpointMeta& b) {
  return a.model == b.model && a.config_yaml == b.config_yaml && a.data_hash == b.data_hash && a.commit == b.commit &&
         a.epoch == b.epoch && a.step == b.step && a.steps_per_epoch == b.steps_per_epoch &&
         a.input_shape == b.input_shape;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  CheckpointMeta meta;
  try {
    meta = tts::learning::CheckpointMetaFromJson(text, "fuzz.pt");
  } catch (const std::runtime_error&) {
    return 0;
  }
  if (!Same(tts::learning::CheckpointMetaFromJson(tts::learning::ToJson(meta), "round trip"), meta)) __builtin_trap();
  try {
    tts::learning::RequireCompatible(meta, "ltp", {64, 3, 32}, "a: 1\n", "fuzz.pt");
  } catch (const std::runtime_error&) {
  }
  return 0;
}
