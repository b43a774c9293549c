// The safety limits YAML: the Panda's file reads as Franka's published joint limits (libfranka's
// control-parameters documentation); bad files are refused
// naming the file and the key.

#include "robots/safety/safety_limits.h"

#include <cstdio>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "common/config/data_path.h"
#include "common/config/yaml_config.h"

namespace tts::robots {
namespace {

std::string PandaYaml() {
  std::ifstream f(config::ResolveDataPath("robots/safety/panda_safety.yaml"));
  return std::string(std::istreambuf_iterator<char>(f), {});
}

// Writes `text` to a temporary file and loads it; returns the error message, or "" if it loaded.
// The file is named after the test: CTest runs this binary's tests in parallel processes, which
// raced on one shared name (one read another's half-written file).
std::string LoadError(const std::string& text) {
  const std::string path = ::testing::TempDir() + "/safety_limits_test_" +
                           ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".yaml";
  std::ofstream(path) << text;
  try {
    LoadSafetyLimits(path);
  } catch (const config::ConfigError& e) {
    std::remove(path.c_str());
    return e.what();
  }
  std::remove(path.c_str());
  return "";
}

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  const size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

TEST(SafetyLimits, PandaFileHoldsFrankasFigures) {
  const SafetyLimits l = PandaSafetyLimits();
  EXPECT_DOUBLE_EQ(l.q_lower[3], -3.0718);
  EXPECT_DOUBLE_EQ(l.q_upper[5], 3.7525);
  EXPECT_DOUBLE_EQ(l.max_velocity[6], 2.61);
  EXPECT_DOUBLE_EQ(l.max_acceleration[1], 7.5);
  EXPECT_DOUBLE_EQ(l.max_jerk[0], 7500);
  EXPECT_GT(l.q_margin_rad, 0);
  EXPECT_LT(l.table_z_m + l.table_clearance_m, l.workspace_max.z());
  EXPECT_GE(l.watchdog_missed_periods, 1);
  EXPECT_TRUE((l.SafeLower().array() < l.SafeUpper().array()).all());
}

TEST(SafetyLimits, TheUnchangedTextLoads) { EXPECT_EQ(LoadError(PandaYaml()), ""); }

TEST(SafetyLimits, BadValuesAreRefusedNamingTheKey) {
  const std::string yaml = PandaYaml();
  std::string e = LoadError(Replace(yaml, "velocity: [2.175,", "velocity: [-2.175,"));
  EXPECT_NE(e.find("joints.velocity"), std::string::npos) << e;
  e = LoadError(Replace(yaml, "max_speed: 1.0", "max_speed: .nan"));
  EXPECT_NE(e.find("tcp.max_speed"), std::string::npos) << e;
  e = LoadError(Replace(yaml, "missed_periods: 5", "missed_periods: 0"));
  EXPECT_NE(e.find("watchdog.missed_periods"), std::string::npos) << e;
  e = LoadError(Replace(yaml, "workspace_max: [ 1.00,", "workspace_max: [ -1.00,"));
  EXPECT_NE(e.find("tcp.workspace_max"), std::string::npos) << e;
  e = LoadError(Replace(yaml, "margin: 0.02", "margin: 0.02\n  margins: 1"));
  EXPECT_NE(e.find("margins"), std::string::npos) << e;
  e = LoadError(Replace(yaml, "  jerk:", "  jerks:"));
  EXPECT_NE(e.find("jerk"), std::string::npos) << e;
  e = LoadError(Replace(yaml, "upper: [ 2.8973,", "upper: [ 2.8973, 1,"));
  EXPECT_NE(e.find("joints.upper"), std::string::npos) << e;
}

}  // namespace
}  // namespace tts::robots
