// tts_planner_oracle's settings: the config file states the defaults, overrides (--set) reach
// their key, bad values are refused naming it, and the registry makes the controller
// (privileged, asking for the perception stand-in) from the committed checkpoint and graphs.

#include "controllers/tts/oracle/planner_oracle_options.h"

#include <gtest/gtest.h>

#include "common/config/data_path.h"
#include "controllers/registry.h"

namespace tts::controllers::oracle {
namespace {

TEST(PlannerOracleOptions, TheConfigFileStatesTheDefaults) {
  const PlannerOracleOptions from_file = ReadPlannerOracleOptions(
      config::ConfigNode::LoadFile(config::ResolveDataPath("controllers/configs/tts_planner_oracle.yaml")));
  EXPECT_EQ(config::DumpFields(from_file), config::DumpFields(PlannerOracleOptions{}));
}

std::string ErrorOf(const std::vector<std::string>& overrides) {
  try {
    ReadPlannerOracleOptions(config::ConfigNode::LoadWithOverrides("", overrides));
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(PlannerOracleOptions, OverridesAndBadValues) {
  const PlannerOracleOptions o = ReadPlannerOracleOptions(
      config::ConfigNode::LoadWithOverrides("", {"variant=no_graph", "settle_s=4", "expert.hover_m=0.15"}));
  EXPECT_EQ(o.planning.variant, "no_graph");
  EXPECT_EQ(o.planning.settle_s, 4.0);
  EXPECT_EQ(o.expert.hover_m, 0.15);
  EXPECT_NE(ErrorOf({"variant=clever"}).find("key 'variant': expected one of full, no_graph, timer"), std::string::npos)
      << ErrorOf({"variant=clever"});
  EXPECT_NE(ErrorOf({"check_every_steps=0"}).find("check_every_steps"), std::string::npos);
  EXPECT_NE(ErrorOf({"expert.descend_speed_mps=0"}).find("descend_speed_mps"), std::string::npos);
  EXPECT_NE(ErrorOf({"graphs.abc=x"}).find("unknown key 'graphs.abc'"), std::string::npos) << ErrorOf({"graphs.abc=x"});
}

TEST(PlannerOracleOptions, TheRegistryMakesItPrivilegedWithThePerceptionStandIn) {
  const ConfiguredController made = MakeConfiguredController("tts_planner_oracle", {"", {"lookahead=2"}});
  ASSERT_TRUE(made.controller);
  const ControllerSpecs s = made.controller->specs();
  EXPECT_EQ(s.name, "tts_planner_oracle");
  EXPECT_TRUE(s.privileged);
  EXPECT_TRUE(s.needs_segmentation);
  EXPECT_EQ(made.settings["lookahead"], 2);
  EXPECT_EQ(made.settings["graphs"]["ss"], "controllers/checkpoints/graphs/trial/ss_human_perceived.json");
  // A graph file that does not exist is named.
  try {
    MakeConfiguredController("tts_planner_oracle", {"", {"graphs.dsb=nowhere.json"}});
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("nowhere.json"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tts::controllers::oracle
