// The expert's settings: controllers/configs/expert.yaml states exactly the defaults, bad
// values are refused naming the key, and the registry reports the effective settings.

#include "controllers/expert/expert_options.h"

#include <gtest/gtest.h>

#include "common/config/data_path.h"
#include "controllers/registry.h"

namespace tts::controllers::expert {
namespace {

TEST(ExpertOptions, TheConfigFileStatesTheDefaults) {
  const ExpertOptions from_file =
      ReadExpertOptions(config::ConfigNode::LoadFile(config::ResolveDataPath("controllers/configs/expert.yaml")));
  EXPECT_EQ(config::DumpFields(from_file), config::DumpFields(ExpertOptions{}));
}

TEST(ExpertOptions, OverridesChangeOnlyTheirKey) {
  const ExpertOptions o =
      ReadExpertOptions(config::ConfigNode::LoadWithOverrides("", {"hover_m=0.2", "planner.max_iterations=500"}));
  EXPECT_EQ(o.hover_m, 0.2);
  EXPECT_EQ(o.planner.max_iterations, 500);
  nlohmann::ordered_json expected = config::DumpFields(ExpertOptions{});
  expected["hover_m"] = 0.2;
  expected["planner"]["max_iterations"] = 500;
  EXPECT_EQ(config::DumpFields(o), expected);
}

std::string ErrorOf(const std::vector<std::string>& overrides) {
  try {
    ReadExpertOptions(config::ConfigNode::LoadWithOverrides("", overrides));
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ExpertOptions, BadValuesAreRefusedNamingTheKey) {
  EXPECT_NE(ErrorOf({"descend_speed_mps=0"}).find("key 'descend_speed_mps': expected a positive number"),
            std::string::npos)
      << ErrorOf({"descend_speed_mps=0"});
  EXPECT_NE(ErrorOf({"human_style_options.pause_probability=2"}).find("pause_probability"), std::string::npos);
  EXPECT_NE(ErrorOf({"max_grasp_width_m=0.09"}).find("at most open_width_m"), std::string::npos);
  EXPECT_NE(ErrorOf({"hover_mm=0.1"}).find("unknown key 'hover_mm'"), std::string::npos);
}

TEST(Registry, ReportsTheEffectiveSettings) {
  const ConfiguredController made = MakeConfiguredController("expert", {"", {"retreat_m=0.15"}});
  ASSERT_TRUE(made.controller);
  EXPECT_EQ(made.settings["retreat_m"], 0.15);
  EXPECT_EQ(made.settings["hover_m"], 0.12);
  EXPECT_TRUE(MakeConfiguredController("idle", {}).settings.empty());
  EXPECT_THROW(MakeConfiguredController("idle", {"", {"x=1"}}), config::ConfigError);
  EXPECT_THROW(MakeConfiguredController("nobody", {}), std::invalid_argument);
}

}  // namespace
}  // namespace tts::controllers::expert
