// The default framing (issue 8): at 128x128, over the first episodes of every family's
// settings, every 4 cm object (weights, cubes, the melon's width) and 4.5 cm block is at least
// 8 px across in the third-person view, a frog at least 4 px, and nothing is cut off at the
// image's edge. docs/cameras.md has the full table (`tts render --scenario S --measure 20`).

#include "harness/rig/framing.h"

#include <gtest/gtest.h>

#include "common/config/data_path.h"

namespace tts::rig {
namespace {

class FramingTest : public ::testing::TestWithParam<const char*> {};

TEST_P(FramingTest, TaskObjectsAreLargeEnoughAndInView) {
  const scenarios::ScenarioSpec spec =
      scenarios::LoadScenario(config::ResolveDataPath(std::string("scenarios/settings/") + GetParam() + ".yaml"));
  FramingOptions options;
  options.episodes = 4;
  int rows = 0;
  for (const FramingRow& r : MeasureFraming(spec, options)) {
    if (r.view != "third_person") continue;
    ++rows;
    EXPECT_EQ(r.visible, r.instances) << GetParam() << ": " << r.kind;
    EXPECT_EQ(r.at_border, 0) << GetParam() << ": " << r.kind << " touches the image's edge";
    const int required = r.kind == "frog" ? 4 : 8;
    EXPECT_GE(r.min_across_px, required) << GetParam() << ": " << r.kind;
  }
  EXPECT_GE(rows, 3);
}

INSTANTIATE_TEST_SUITE_P(Settings, FramingTest,
                         ::testing::Values("dsb_seen", "dsb_perturbed", "ss_seen", "ss_unseen", "dpp_seen",
                                           "dpp_unseen", "dpp_perturbed"));

}  // namespace
}  // namespace tts::rig
