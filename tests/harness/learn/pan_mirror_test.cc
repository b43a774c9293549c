#include "harness/learn/pan_mirror.h"

#include <gtest/gtest.h>

#include "common/config/yaml_config.h"
#include "common/relations/vocabulary.h"
#include "controllers/tts/relation/ltp_config.h"

namespace tts::learn {
namespace {

namespace rel = relations;

perception::InstanceView View(const std::string& label) {
  perception::InstanceView v;
  v.label = label;
  return v;
}

TEST(PanMirror, SwapsOnlyThePansNouns) {
  EXPECT_EQ(MirrorPanNoun("left_pan"), "right_pan");
  EXPECT_EQ(MirrorPanNoun("right_pan"), "left_pan");
  EXPECT_EQ(MirrorPanNoun("frog_1"), "frog_1");
  EXPECT_EQ(MirrorPanNoun("gripper"), "gripper");

  std::vector<std::vector<perception::InstanceView>> views{{View("left_pan"), View("red_weight")},
                                                           {View("right_pan"), View("gripper")}};
  EXPECT_TRUE(PerceivesPan(views));
  MirrorPanLabels(&views);
  EXPECT_EQ(views[0][0].label, "right_pan");
  EXPECT_EQ(views[0][1].label, "red_weight");
  EXPECT_EQ(views[1][0].label, "left_pan");
  EXPECT_EQ(views[1][1].label, "gripper");
  EXPECT_FALSE(PerceivesPan({{View("red_block"), View("gripper")}, {}}));
}

TEST(PanMirror, TheScaleFlipsLowerAndHigherAndKeepsItsOrder) {
  const int lower = rel::Code(rel::kLower), higher = rel::Code(rel::kHigher), level = rel::Code(rel::kLevel);
  const LabelledPair a = MirrorPair("left_pan", "right_pan", lower);
  EXPECT_EQ(a.subject, "left_pan");
  EXPECT_EQ(a.object, "right_pan");
  EXPECT_EQ(a.code, higher);
  EXPECT_EQ(MirrorPair("left_pan", "right_pan", higher).code, lower);
  EXPECT_EQ(MirrorPair("left_pan", "right_pan", level).code, level);
}

TEST(PanMirror, APairWithOnePanFollowsItsInstance) {
  const int in = rel::Code(rel::kIn);
  const LabelledPair a = MirrorPair("blue_weight", "right_pan", in);
  EXPECT_EQ(a.subject, "blue_weight");
  EXPECT_EQ(a.object, "left_pan");
  EXPECT_EQ(a.code, in);
  const LabelledPair b = MirrorPair("gripper", "blue_weight", rel::Code(rel::kGrasped));
  EXPECT_EQ(b.subject, "gripper");
  EXPECT_EQ(b.object, "blue_weight");
}

TEST(PanMirror, TheDataSectionReadsTheSwitch) {
  const auto on = config::ConfigNode::Parse("files: [a.h5]\nmirror_pans: true\n", "test.yaml");
  EXPECT_TRUE(relation::LtpDataConfigFromNode(on).mirror_pans);
  const auto off = config::ConfigNode::Parse("files: [a.h5]\n", "test.yaml");
  EXPECT_FALSE(relation::LtpDataConfigFromNode(off).mirror_pans);
  const auto bad = config::ConfigNode::Parse("files: [a.h5]\nmirror_pans: 3\n", "test.yaml");
  EXPECT_ANY_THROW(relation::LtpDataConfigFromNode(bad));
}

}  // namespace
}  // namespace tts::learn
