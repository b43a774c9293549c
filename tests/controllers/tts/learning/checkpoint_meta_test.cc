#include "controllers/tts/learning/checkpoint_meta.h"

#include <cstdint>
#include <string>
#include <utility>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace tts::learning {
namespace {

CheckpointMeta Meta() {
  CheckpointMeta m;
  m.model = "ltp";
  m.config_yaml = "model: ltp\n";
  m.data_hash = "0123456789abcdef";
  m.commit = "abc";
  m.epoch = 2;
  m.step = 40;
  m.steps_per_epoch = 20;
  m.input_shape = {2, 4, 32, 15, 9};
  return m;
}

TEST(CheckpointMeta, RoundTripsThroughJson) {
  const auto m = CheckpointMetaFromJson(ToJson(Meta()), "x");
  EXPECT_EQ(m.model, "ltp");
  EXPECT_EQ(m.config_yaml, "model: ltp\n");
  EXPECT_EQ(m.step, 40);
  EXPECT_EQ(m.input_shape, Meta().input_shape);
}

TEST(CheckpointMeta, MismatchesAreRefusedNamingTheField) {
  const auto m = Meta();
  EXPECT_NO_THROW(RequireCompatible(m, "ltp", m.input_shape, m.config_yaml, "c.pt"));
  try {
    RequireCompatible(m, "ltp", {2, 4, 16, 15, 9}, "", "c.pt");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("c.pt: checkpoint input_shape [2, 4, 32, 15, 9]"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(RequireCompatible(m, "tracks", m.input_shape, "", "c.pt"), std::runtime_error);
  EXPECT_THROW(RequireCompatible(m, "ltp", m.input_shape, "model: ltp\nx: 1\n", "c.pt"), std::runtime_error);
  EXPECT_THROW(CheckpointMetaFromJson("{\"model\": \"ltp\"}", "c.pt"), std::runtime_error);
  EXPECT_THROW(CheckpointMetaFromJson("not json", "c.pt"), std::runtime_error);
}

// Found by fuzz/checkpoint_meta_fuzzer.cc (fuzz/corpus/checkpoint_meta/crash-epoch-1e30.json): a
// float or an integer beyond int64 was cast to int64 (undefined behaviour); now refused by key.
TEST(CheckpointMeta, NumbersMustBeInt64Integers) {
  const std::string good = ToJson(Meta());
  EXPECT_NO_THROW(CheckpointMetaFromJson(good, "c.pt"));
  auto with = [&](const std::string& from, const std::string& to) {
    std::string text = good;
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return text.replace(at, from.size(), to);
  };
  const std::pair<std::string, std::string> bad[] = {
      {"\"epoch\": 2", "\"epoch\": 1e30"},
      {"\"epoch\": 2", "\"epoch\": 2.5"},
      {"\"step\": 40", "\"step\": 18446744073709551615"},
      {"\"steps_per_epoch\": 20", "\"steps_per_epoch\": \"20\""},
      {"\"model\": \"ltp\"", "\"model\": 3"},
  };
  for (const auto& [from, to] : bad) {
    const std::string key = from.substr(1, from.find('"', 1) - 1);
    try {
      CheckpointMetaFromJson(with(from, to), "c.pt");
      ADD_FAILURE() << to;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("c.pt: checkpoint metadata: key '" + key + "' must be"), std::string::npos)
          << e.what();
    }
  }
  EXPECT_THROW(CheckpointMetaFromJson("[1, 2]", "c.pt"), std::runtime_error);
  nlohmann::json shape = nlohmann::json::parse(good);
  shape["input_shape"] = {2, 4.5};
  EXPECT_THROW(CheckpointMetaFromJson(shape.dump(), "c.pt"), std::runtime_error);
  EXPECT_EQ(CheckpointMetaFromJson(with("\"step\": 40", "\"step\": 9223372036854775807"), "c.pt").step, INT64_MAX);
}

TEST(Fnv1a, KnownValueAndSensitivity) {
  Fnv1a h;
  EXPECT_EQ(h.Hex(), "cbf29ce484222325");  // the offset basis: nothing hashed
  h.Update("a", 1);
  EXPECT_EQ(h.Hex(), "af63dc4c8601ec8c");  // FNV-1a 64 of "a"
}

}  // namespace
}  // namespace tts::learning
