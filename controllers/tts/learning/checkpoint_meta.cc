#include "controllers/tts/learning/checkpoint_meta.h"

#include <cstdint>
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
  auto at = [&](const char* key) -> const nlohmann::json& {
    if (!j.is_object() || !j.contains(key))
      throw std::runtime_error(source + ": checkpoint metadata: missing key '" + key + "'");
    return j.at(key);
  };
  auto wrong = [&](const std::string& key, const char* expected, const nlohmann::json& v) {
    return std::runtime_error(source + ": checkpoint metadata: key '" + key + "' must be " + expected + ", not " +
                              v.type_name());
  };
  auto get_string = [&](const char* key, std::string& out) {
    const nlohmann::json& v = at(key);
    if (!v.is_string()) throw wrong(key, "a string", v);
    out = v.get<std::string>();
  };
  // A JSON integer only: nlohmann would cast a float (1.5, 1e30) or a too large unsigned to int64
  // (the latter undefined behaviour, found by fuzz/checkpoint_meta_fuzzer.cc).
  auto as_int64 = [&](const std::string& key, const nlohmann::json& v) -> int64_t {
    if (v.is_number_unsigned() && v.get<uint64_t>() > static_cast<uint64_t>(INT64_MAX))
      throw wrong(key, "an integer below 2^63", v);
    if (!v.is_number_integer()) throw wrong(key, "an integer", v);
    return v.get<int64_t>();
  };
  get_string("model", m.model);
  get_string("config_yaml", m.config_yaml);
  get_string("data_hash", m.data_hash);
  get_string("commit", m.commit);
  m.epoch = as_int64("epoch", at("epoch"));
  m.step = as_int64("step", at("step"));
  m.steps_per_epoch = as_int64("steps_per_epoch", at("steps_per_epoch"));
  const nlohmann::json& shape = at("input_shape");
  if (!shape.is_array()) throw wrong("input_shape", "a list of integers", shape);
  for (size_t i = 0; i < shape.size(); ++i)
    m.input_shape.push_back(as_int64("input_shape[" + std::to_string(i) + "]", shape[i]));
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
