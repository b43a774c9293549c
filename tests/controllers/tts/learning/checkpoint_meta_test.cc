#include "controllers/tts/learning/checkpoint_meta.h"

#include <gtest/gtest.h>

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

TEST(Fnv1a, KnownValueAndSensitivity) {
  Fnv1a h;
  EXPECT_EQ(h.Hex(), "cbf29ce484222325");  // the offset basis: nothing hashed
  h.Update("a", 1);
  EXPECT_EQ(h.Hex(), "af63dc4c8601ec8c");  // FNV-1a 64 of "a"
}

}  // namespace
}  // namespace tts::learning
