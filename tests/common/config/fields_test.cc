// The one description of a config struct: strict reading, dumping with defaults, and
// command-line overrides (--set key.path=value).

#include "common/config/fields.h"

#include <gtest/gtest.h>

#include "common/config/yaml_config.h"

namespace tts::config {

struct Inner {
  int steps = 3;
  bool on = false;
};
struct Outer {
  double speed_mps = 0.5;
  std::string name = "a";
  Inner inner;
};

template <class V>
void DescribeFields(Inner& o, V& v) {
  v("steps", o.steps);
  v("on", o.on);
}
template <class V>
void DescribeFields(Outer& o, V& v) {
  v("speed_mps", o.speed_mps);
  v("name", o.name);
  v.Section("inner", o.inner);
}

namespace {

Outer Read(const std::string& yaml) {
  Outer o;
  ReadFields(ConfigNode::Parse(yaml, "test.yaml"), &o);
  return o;
}

std::string ErrorOf(const std::string& yaml) {
  try {
    Read(yaml);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Fields, AbsentKeysKeepTheirDefaults) {
  const Outer o = Read("inner: {on: true}");
  EXPECT_EQ(o.speed_mps, 0.5);
  EXPECT_EQ(o.inner.steps, 3);
  EXPECT_TRUE(o.inner.on);
  EXPECT_EQ(Read("").name, "a");
}

TEST(Fields, UnknownKeysAreRefusedWithTheirPath) {
  EXPECT_NE(ErrorOf("sped_mps: 1").find("unknown key 'sped_mps'"), std::string::npos) << ErrorOf("sped_mps: 1");
  EXPECT_NE(ErrorOf("inner: {stepz: 1}").find("test.yaml: unknown key 'inner.stepz'"), std::string::npos);
}

TEST(Fields, WrongTypesNameTheKey) {
  EXPECT_NE(ErrorOf("inner: {steps: 1.5}").find("key 'inner.steps': expected a whole number"), std::string::npos);
  EXPECT_NE(ErrorOf("inner: 4").find("key 'inner': expected a map of settings"), std::string::npos);
  EXPECT_NE(ErrorOf("[1, 2]").find("expected a map of settings"), std::string::npos);
}

TEST(Fields, DumpHasEveryFieldInOrderAndReadsBackEqual) {
  Outer o;
  o.speed_mps = 0.25;
  o.inner.on = true;
  const nlohmann::ordered_json j = DumpFields(o);
  EXPECT_EQ(j.dump(), R"({"speed_mps":0.25,"name":"a","inner":{"steps":3,"on":true}})");
  const Outer back = Read(j.dump());  // JSON is YAML
  EXPECT_EQ(DumpFields(back), j);
}

TEST(Overrides, SetNestedKeysOverTheFileAndCreateMissingMaps) {
  Outer o;
  ReadFields(ConfigNode::LoadWithOverrides("", {"inner.steps=7", "speed_mps=0.1", "name=b"}), &o);
  EXPECT_EQ(o.inner.steps, 7);
  EXPECT_EQ(o.speed_mps, 0.1);
  EXPECT_EQ(o.name, "b");
}

TEST(Overrides, UnknownKeyIsRefusedNamingTheOverride) {
  Outer o;
  try {
    ReadFields(ConfigNode::LoadWithOverrides("", {"inner.stepz=7"}), &o);
    FAIL() << "accepted an unknown key";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("--set inner.stepz=7"), std::string::npos) << what;
    EXPECT_NE(what.find("unknown key 'inner.stepz'"), std::string::npos) << what;
  }
}

TEST(Overrides, MalformedOverridesAreRefused) {
  EXPECT_THROW(ConfigNode::LoadWithOverrides("", {"speed_mps"}), ConfigError);
  EXPECT_THROW(ConfigNode::LoadWithOverrides("", {"=1"}), ConfigError);
  EXPECT_THROW(ConfigNode::LoadWithOverrides("", {"inner..steps=1"}), ConfigError);
  EXPECT_THROW(ConfigNode::LoadWithOverrides("", {"speed_mps=1", "speed_mps.x=2"}), ConfigError);
  EXPECT_THROW(ConfigNode::LoadWithOverrides("", {"a=[1,"}), ConfigError);
}

}  // namespace
}  // namespace tts::config
