#include "controllers/tts/learning/checkpoint_meta.h"

#include <cstdio>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace tts::learning {

std::string ToJson(const CheckpointMeta& m) {
  nlohmann::json j;
  j["model"] = m.model;
  j["config_yaml"] = m.config_yaml;
  j["data_hash"] = m.data_hash;
  j["commit"] = m.commit;
  j["epoch"] = m.epoch;
  j["step"] = m.step;
  j["steps_per_epoch"] = m.steps_per_epoch;
  j["input_shape"] = m.input_shape;
  return j.dump(2);
}

CheckpointMeta CheckpointMetaFromJson(const std::string& text, const std::string& source) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const std::exception& e) {
    throw std::runtime_error(source + ": checkpoint metadata is not JSON (" + e.what() + ")");
  }
  CheckpointMeta m;
  auto get = [&](const char* key, auto& out) {
    if (!j.contains(key)) throw std::runtime_error(source + ": checkpoint metadata: missing key '" + key + "'");
    try {
      j.at(key).get_to(out);
    } catch (const std::exception& e) {
      throw std::runtime_error(source + ": checkpoint metadata: key '" + key + "' has the wrong type (" + e.what() +
                               ")");
    }
  };
  get("model", m.model);
  get("config_yaml", m.config_yaml);
  get("data_hash", m.data_hash);
  get("commit", m.commit);
  get("epoch", m.epoch);
  get("step", m.step);
  get("steps_per_epoch", m.steps_per_epoch);
  get("input_shape", m.input_shape);
  return m;
}

namespace {
std::string ShapeString(const std::vector<int64_t>& s) {
  std::ostringstream o;
  o << "[";
  for (size_t i = 0; i < s.size(); ++i) o << (i ? ", " : "") << s[i];
  o << "]";
  return o.str();
}
}  // namespace

void RequireCompatible(const CheckpointMeta& stored, const std::string& model, const std::vector<int64_t>& input_shape,
                       const std::string& expected_config_yaml, const std::string& path) {
  if (stored.model != model) {
    throw std::runtime_error(path + ": checkpoint is of model '" + stored.model + "', expected '" + model + "'");
  }
  if (stored.input_shape != input_shape) {
    throw std::runtime_error(path + ": checkpoint input_shape " + ShapeString(stored.input_shape) +
                             " does not match the model's " + ShapeString(input_shape));
  }
  if (!expected_config_yaml.empty() && stored.config_yaml != expected_config_yaml) {
    throw std::runtime_error(path +
                             ": checkpoint was trained with another config (config_yaml differs); "
                             "use the same --config, or a new --out to start afresh");
  }
}

void Fnv1a::Update(const void* data, size_t bytes) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < bytes; ++i) {
    h_ ^= p[i];
    h_ *= 0x100000001b3ull;  // the 64-bit FNV prime
  }
}

std::string Fnv1a::Hex() const {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h_));
  return buf;
}

}  // namespace tts::learning
