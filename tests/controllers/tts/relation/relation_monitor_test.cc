#include "controllers/tts/relation/relation_monitor.h"

#include <gtest/gtest.h>

#include <deque>

#include "common/relations/vocabulary.h"
#include "controllers/tts/perception/perception_stand_in.h"

namespace tts::relation {
namespace {

namespace rel = tts::relations;

// An LTP whose argmax for (red_block, blue_block) follows a script, one entry per call; every
// other pair's logits are 0 (argmax: the first feasible relation).
class ScriptedLtp final : public LtpPredictor {
 public:
  explicit ScriptedLtp(std::deque<std::string> script) : script_(std::move(script)) {}
  std::vector<float> Logits(const LtpInput& input) override {
    const int n = input.size(), R = static_cast<int>(rel::Vocabulary().size());
    std::vector<float> logits(static_cast<size_t>(n) * n * R, 0.f);
    const int i = input.index_of("red_block"), j = input.index_of("blue_block");
    if (i < 0 || j < 0) return logits;
    logits[(static_cast<size_t>(i) * n + j) * R + rel::Code(script_.front())] = 5.f;
    script_.pop_front();
    return logits;
  }
  const LtpConfig& config() const override { return config_; }
  const learning::CheckpointMeta& meta() const override { return meta_; }
  int64_t num_parameters() const override { return 0; }

 private:
  std::deque<std::string> script_;
  LtpConfig config_;
  learning::CheckpointMeta meta_;
};

// Two 16x16 views with a red block (id 1) and a blue block (id 2).
std::vector<robots::CameraFrame> Views() {
  std::vector<robots::CameraFrame> views(2);
  for (auto& f : views) {
    f.rgb = robots::RgbImage(16, 16);
    f.depth_m = robots::DepthImage(16, 16);
    f.segmentation = robots::SegmentationImage(16, 16);
    f.K = {16, 16, 10.0, 10.0, 8.0, 8.0};
    f.world_T_cam = Eigen::Isometry3d(Eigen::Translation3d(0, 0, 5));
    for (int v = 2; v < 6; ++v)
      for (int u = 2; u < 6; ++u) {
        f.segmentation.at(u, v) = 1;
        f.segmentation.at(u + 8, v + 8) = 2;
        f.depth_m.at(u, v) = f.depth_m.at(u + 8, v + 8) = 2.0f;
      }
  }
  return views;
}

TEST(LtpMonitor, TableIsDebouncedAndChangesAreReportedOnce) {
  auto ltp = std::make_shared<ScriptedLtp>(std::deque<std::string>{"apart", "on", "apart", "on", "on", "on"});
  auto monitor = MakeLtpMonitor(ltp, 2);
  EXPECT_EQ(monitor->mode(), "only_ltp");
  const auto views = Views();
  perception::PerceptionStandIn perception({}, 1);
  const perception::LabelMap labels = {{1, "red_block"}, {2, "blue_block"}};
  std::vector<std::vector<perception::InstanceView>> instances;
  for (const auto& v : views) instances.push_back(perception.Perceive(v, labels));

  std::vector<int> table;
  std::vector<size_t> changes;
  for (int k = 0; k < 6; ++k) {
    const RelationCheck check = monitor->Check(views, instances, 0.08);
    // Both ordered pairs of two objects are perceived and have feasible relations.
    ASSERT_EQ(check.table.size(), 2u);
    table.push_back(check.CodeOf("red_block", "blue_block"));
    changes.push_back(check.changes.size());
    if (!check.changes.empty()) {
      EXPECT_EQ(check.events.at(0), "flag (red_block, apart -> on, blue_block)");
      EXPECT_EQ(check.verifier_calls, 0);
      EXPECT_EQ(check.modelled_compute_s, 0.0);
    }
  }
  const int apart = rel::Code("apart"), on = rel::Code("on");
  // A single "on" between two "apart"s is ignored; two agreeing checks make the change.
  EXPECT_EQ(table, (std::vector<int>{apart, apart, apart, apart, on, on}));
  EXPECT_EQ(changes, (std::vector<size_t>{0, 0, 0, 0, 1, 0}));
  EXPECT_EQ(monitor->Check(views, {{}, {}}, 0.08).table.size(), 0u);  // nothing perceived
  monitor->Reset();
}

TEST(LtpMonitor, RefusesNoModel) { EXPECT_THROW(MakeLtpMonitor(nullptr, 2), std::invalid_argument); }

}  // namespace
}  // namespace tts::relation
