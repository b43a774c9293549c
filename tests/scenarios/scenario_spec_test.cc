// Scenario files: the seven settings load; malformed files are refused up front, naming the
// file, the key and what was expected; variants need no code.

#include "scenarios/scenario_spec.h"

#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "common/config/data_path.h"
#include "common/config/yaml_config.h"
#include "scenarios/task.h"

namespace tts::scenarios {
namespace {

std::string SettingText(const std::string& name) {
  std::ifstream file(config::ResolveDataPath("scenarios/settings/" + name + ".yaml"));
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

// The setting's text with one edit; fails the test if `from` is not in it.
std::string Edited(const std::string& setting, const std::string& from, const std::string& to) {
  std::string text = SettingText(setting);
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' not in " << setting;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// The message of the ConfigError that parsing gives ("" if none).
std::string Refusal(const std::string& yaml) {
  try {
    ParseScenario(yaml, "bad_scenario.yaml");
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "";
}

#define EXPECT_REFUSED(yaml, key, expected)                                     \
  do {                                                                          \
    const std::string message = Refusal(yaml);                                  \
    EXPECT_NE(message.find("bad_scenario.yaml"), std::string::npos) << message; \
    EXPECT_NE(message.find(key), std::string::npos) << message;                 \
    EXPECT_NE(message.find(expected), std::string::npos) << message;            \
  } while (0)

TEST(ScenarioSpec, TheSevenSettingsLoad) {
  const struct {
    const char* name;
    Family family;
    Setting setting;
  } settings[] = {{"dsb_seen", Family::kDsb, Setting::kSeen},
                  {"dsb_perturbed", Family::kDsb, Setting::kPerturbed},
                  {"ss_seen", Family::kSs, Setting::kSeen},
                  {"ss_unseen", Family::kSs, Setting::kUnseen},
                  {"dpp_seen", Family::kDpp, Setting::kSeen},
                  {"dpp_unseen", Family::kDpp, Setting::kUnseen},
                  {"dpp_perturbed", Family::kDpp, Setting::kPerturbed}};
  for (const auto& s : settings) {
    const ScenarioSpec spec = LoadScenario(std::string("scenarios/settings/") + s.name + ".yaml");
    EXPECT_EQ(spec.name, s.name);
    EXPECT_EQ(spec.family, s.family) << s.name;
    EXPECT_EQ(spec.setting, s.setting) << s.name;
    EXPECT_GT(spec.time_limit_s, 30) << s.name;
    EXPECT_EQ(spec.cameras.front().width, 128);
    EXPECT_EQ(spec.EpisodeSeed(3), spec.base_seed + 3);
    EXPECT_EQ(spec.setting == Setting::kPerturbed, !spec.perturbations.empty()) << s.name;
  }
  const ScenarioSpec dsb = LoadScenario("scenarios/settings/dsb_perturbed.yaml");
  ASSERT_EQ(dsb.perturbations.size(), 2u);
  EXPECT_EQ(dsb.perturbations[0].trigger, TriggerType::kTime);
  EXPECT_EQ(dsb.perturbations[1].trigger, TriggerType::kGoalHolds);
  EXPECT_EQ(dsb.perturbations[1].effect, EffectType::kRemoveFrogs);
  EXPECT_EQ(dsb.balance.weights.size(), 3u);
  EXPECT_EQ(LoadScenario("scenarios/settings/ss_unseen.yaml").stacking.orders.size(), 5u);
}

TEST(ScenarioSpec, SeedListsAndBases) {
  const ScenarioSpec list = ParseScenario(Edited("ss_seen", "seeds: {base: 3000}", "seeds: [7, 9]"), "s.yaml");
  EXPECT_EQ(list.EpisodeSeed(0), 7u);
  EXPECT_EQ(list.EpisodeSeed(1), 9u);
  EXPECT_EQ(list.EpisodeSeed(5), 5u) << "past the list: base (0) + i";
}

TEST(ScenarioSpec, AnUnknownKeyIsRefused) {
  EXPECT_REFUSED(Edited("ss_seen", "time_limit_s: 90", "time_limit_s: 90\ntime_limt: 3"), "time_limt",
                 "expected one of");
  EXPECT_REFUSED(Edited("ss_seen", "mass: 0.1,\n     rgba: [0.95", "mass: 0.1, colour: red,\n     rgba: [0.95"),
                 "objects[1].colour", "expected one of");
  EXPECT_REFUSED(Edited("dsb_seen", "tray_rim: 0.025", "tray_rim: 0.025\n  rim: 1"), "balance.rim", "expected one of");
}

TEST(ScenarioSpec, AWrongTypeIsRefused) {
  EXPECT_REFUSED(Edited("ss_seen", "time_limit_s: 90", "time_limit_s: soon"), "time_limit_s", "expected a number");
  EXPECT_REFUSED(Edited("ss_seen", "size: [0.045, 0.045, 0.045], mass: 0.1,\n     rgba: [0.85",
                        "size: 0.045, mass: 0.1,\n     rgba: [0.85"),
                 "objects[0].size", "expected a list of 3 numbers");
  EXPECT_REFUSED(Edited("dsb_seen", "count: [3, 5]", "count: many"), "objects[0].count", "whole number");
  EXPECT_REFUSED(Edited("ss_seen", "width: 128 ", "width: 128.5 "), "cameras.width", "whole number");
}

TEST(ScenarioSpec, ABadShapeIsRefused) {
  EXPECT_REFUSED(Edited("dpp_seen", "shape: capsule, radius: 0.02", "shape: pyramid, radius: 0.02"), "objects[0].shape",
                 "one of box, sphere, cylinder, capsule");
  EXPECT_REFUSED(Edited("dpp_seen", "size: [0.04, 0.04, 0.04], mass: 0.08,\n     rgba: [0.95, 0.85",
                        "size: [0.04, -0.04, 0.04], mass: 0.08,\n     rgba: [0.95, 0.85"),
                 "objects[2].size", "three positive lengths");
  EXPECT_REFUSED(Edited("dpp_seen", "radius: 0.025, length: 0.02", "radius: 0.025"), "objects[1].length", "missing");
}

TEST(ScenarioSpec, ANegativeMassIsRefused) {
  EXPECT_REFUSED(Edited("dsb_seen", "mass: [0.03, 0.05]", "mass: -0.03"), "objects[1].mass", "a mass > 0 kg");
  EXPECT_REFUSED(Edited("dsb_seen", "mass: [0.03, 0.05]", "mass: [0.05, 0.03]"), "objects[1].mass", "min <= max");
  EXPECT_REFUSED(Edited("dsb_seen", "beam_mass: 1.0", "beam_mass: -1"), "balance.beam_mass", "a mass > 0 kg");
}

TEST(ScenarioSpec, AnEmptyStackingOrderIsRefused) {
  EXPECT_REFUSED(Edited("ss_seen", "- [red_block, yellow_block, blue_block]", "- []"), "stacking.orders[0]",
                 "at least two block names");
  EXPECT_REFUSED(Edited("ss_seen",
                        "orders:                          # one drawn per episode, bottom to top\n    - [red_block, "
                        "yellow_block, blue_block]",
                        "orders: []"),
                 "stacking.orders", "non-empty list of stacking orders");
  EXPECT_REFUSED(Edited("ss_seen", "[red_block, yellow_block, blue_block]", "[red_block, green_block, blue_block]"),
                 "stacking.orders[0][1]", "the name of an object");
  EXPECT_REFUSED(Edited("ss_seen", "[red_block, yellow_block, blue_block]", "[red_block, red_block, blue_block]"),
                 "stacking.orders[0][1]", "not already in this order");
}

TEST(ScenarioSpec, AnUnknownPerturbationTriggerOrEffectIsRefused) {
  EXPECT_REFUSED(Edited("dsb_perturbed", "type: time, time_s: 6", "type: sunrise, time_s: 6"),
                 "perturbations[0].trigger.type", "one of time, target_grasped, weight_placed, placed, goal_holds");
  EXPECT_REFUSED(Edited("dsb_perturbed", "type: add_frogs", "type: add_toads"), "perturbations[0].effect.type",
                 "one of add_frogs, remove_frogs, take_from_gripper");
  EXPECT_REFUSED(Edited("dsb_perturbed", "type: goal_holds", "type: weight_placed, k: 4"), "perturbations[1].trigger.k",
                 "at most the number of weights");
  EXPECT_REFUSED(Edited("dpp_perturbed", "type: take_from_gripper, region: snatch_area", "type: add_frogs, count: 1"),
                 "perturbations[0].effect.type", "add_frogs / remove_frogs are dsb's");
  EXPECT_REFUSED(Edited("dpp_perturbed", "type: target_grasped", "type: time"), "perturbations[0].trigger.time_s",
                 "missing");
}

TEST(ScenarioSpec, NamesThatReferToNothingAreRefused) {
  EXPECT_REFUSED(Edited("ss_seen", "region: blocks_area}\n  - {name: yellow", "region: shelf}\n  - {name: yellow"),
                 "objects[0].region", "the name of a region");
  EXPECT_REFUSED(
      Edited("dsb_seen", "weights: [brown_weight, blue_weight, red_weight]", "weights: [brown_weight, gold_weight]"),
      "balance.weights[1]", "the name of an object");
  EXPECT_REFUSED(Edited("dpp_seen", "{object: potato, into: green_box}", "{object: potato, into: red_box}"),
                 "specifications[0].place[1].into", "the name of a container");
  EXPECT_REFUSED(Edited("ss_seen", "{name: blue_block,", "{name: red_block,"), "objects[2].name", "not used");
  EXPECT_REFUSED(Edited("ss_seen", "{order}", "{oder}"), "instruction", "placeholders");
  EXPECT_REFUSED(Edited("ss_seen", "family: ss", "family: sss"), "family", "one of dsb, ss, dpp");
  EXPECT_REFUSED(Edited("ss_seen", "stacking:", "balance: {frogs: red_block, weights: [blue_block]}\nstacking:"),
                 "balance", "belongs to dsb");
  EXPECT_REFUSED(
      Edited("ss_seen", "centre: [0.50, 0.0], size: [0.30, 0.50]", "centre: [0.75, 0.0], size: [0.20, 0.20]"),
      "regions[0].size", "reach");
  EXPECT_REFUSED(Edited("ss_seen", "scene: scenarios/scenes/default.yaml", "scene: scenarios/scenes/none.yaml"),
                 "scene", "cannot open");
}

TEST(ScenarioSpec, ValuesPastTheLimitsAreRefused) {
  // Each of these once ran for ever or allocated until the machine's memory was gone.
  EXPECT_REFUSED(Edited("ss_seen", "time_limit_s: 90", "time_limit_s: 1e12"), "time_limit_s", "at most 3600 s");
  EXPECT_REFUSED(Edited("dsb_seen", "count: [3, 5]", "count: 2147483647"), "objects[0].count", "at most 20");
  EXPECT_REFUSED(Edited("dsb_seen", "count: [3, 5]", "count: [1, 100000000]"), "objects[0].count", "at most 20");
  EXPECT_REFUSED(Edited("dsb_perturbed", "{type: add_frogs, count: 2}", "{type: add_frogs, count: [1, 2147483647]}"),
                 "perturbations[0].effect.count", "at most 20");
  EXPECT_REFUSED(Edited("dsb_seen", "tray_rim: 0.025", "tray_rim: 0.025\n  max_redraws: 2000000000"),
                 "balance.max_redraws", "from 1 to 10000");
  EXPECT_REFUSED(Edited("dsb_seen", "arm_length: 0.16", "arm_length: 50"), "balance.arm_length", "at most 0.3 m");
  EXPECT_REFUSED(Edited("dpp_seen", "position: [0.61, 0.17]", "position: [9e18, 0.17]"), "containers[0].position",
                 "within 1.5 m");
  EXPECT_REFUSED(
      Edited("dsb_perturbed", "{type: remove_frogs, count: 2}", "{type: add_frogs, count: 20}\n    repeat: 3"),
      "objects", "at most 60");
}

TEST(ScenarioSpec, InstanceNamesMayNotCollide) {
  // extra_1 first, then `extra` with three instances named extra_1..extra_3.
  const std::string extra =
      "  - {name: extra_1, shape: box, size: [0.04, 0.04, 0.04], region: blocks_area}\n"
      "  - {name: extra, shape: box, size: [0.04, 0.04, 0.04], region: blocks_area, count: 3}\n";
  EXPECT_REFUSED(Edited("ss_seen", "objects:\n", "objects:\n" + extra), "objects[1].count", "no other object uses");
}

TEST(ScenarioSpec, AFileThatIsNoTextFileIsRefused) {
  try {
    LoadScenario("/dev/zero");
    ADD_FAILURE() << "/dev/zero loaded";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/zero: not a regular file"), std::string::npos) << e.what();
  }
  EXPECT_REFUSED(Edited("ss_seen", "scene: scenarios/scenes/default.yaml", "scene: /dev/zero"), "scene",
                 "not a regular file");
}

TEST(ScenarioSpec, MissingFilesAndBadYamlAreRefused) {
  EXPECT_THROW(LoadScenario("scenarios/settings/no_such_setting.yaml"), config::ConfigError);
  EXPECT_NE(Refusal("family: [dsb").find("bad_scenario.yaml"), std::string::npos);
}

TEST(ScenarioSpec, AFourthBlockNeedsNoCode) {
  std::string text =
      Edited("ss_seen", "[red_block, yellow_block, blue_block]", "[red_block, yellow_block, blue_block, green_block]");
  text +=
      "  - {name: green_block, label: green block, shape: box, size: [0.045, 0.045, 0.045], mass: 0.1,\n"
      "     rgba: [0.2, 0.7, 0.3, 1], region: blocks_area}\n";
  const ScenarioSpec spec = ParseScenario(text, "ss_four.yaml");
  Task task(spec, 1);
  EXPECT_EQ(task.instruction(),
            "stack the blocks from bottom to top: red block, yellow block, blue block, green block");
  int on = 0;
  for (const relations::Triplet& c : task.goal()) on += c.relation == "on";
  EXPECT_EQ(on, 3);
  EXPECT_EQ(task.goal()[2], (relations::Triplet{"green_block", "on", "blue_block"}));
  EXPECT_EQ(task.objects().size(), 4u);
}

TEST(ScenarioSpec, AnotherFrogCountRangeNeedsNoCode) {
  const ScenarioSpec spec = ParseScenario(Edited("dsb_seen", "count: [3, 5]", "count: [6, 6]"), "dsb_six.yaml");
  for (uint64_t seed = 0; seed < 5; ++seed) {
    Task task(spec, seed);
    int frogs = 0;
    for (const TaskObject& o : task.objects()) frogs += o.role == TaskObject::Role::kFrog;
    EXPECT_EQ(frogs, 6);
  }
  // More than a tray holds is refused when the episode is drawn.
  const ScenarioSpec too_many = ParseScenario(Edited("dsb_seen", "count: [3, 5]", "count: [9, 9]"), "dsb_nine.yaml");
  try {
    Task task(too_many, 0);
    ADD_FAILURE() << "nine frogs do not fit";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("dsb_nine.yaml"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tts::scenarios
