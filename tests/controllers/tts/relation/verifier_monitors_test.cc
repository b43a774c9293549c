#include <gtest/gtest.h>

#include <deque>

#include "common/relations/vocabulary.h"
#include "controllers/tts/relation/relation_monitor.h"
#include "tests/controllers/tts/relation/scripted_ltp.h"
#include "tests/controllers/tts/relation/two_block_views.h"

namespace tts::relation {
namespace {

namespace rel = tts::relations;

using testing::ScriptedLtp;

// A verifier answering (red_block, blue_block) from a script ("" = no answer); other pairs get
// their first feasible relation. Counts the pairs it is asked about.
class ScriptedVerifier final : public RelationVerifier {
 public:
  explicit ScriptedVerifier(std::deque<std::string> script) : script_(std::move(script)) {}
  std::string name() const override { return "scripted"; }
  const VerifierFeatureConfig& features() const override { return features_; }
  double modelled_call_s() const override { return 2.0; }
  std::vector<VerifierAnswer> Verify(const std::vector<VerifierInput>& pairs) override {
    std::vector<VerifierAnswer> out;
    for (const auto& p : pairs) {
      ++calls;
      VerifierAnswer a;
      if (p.subject == "red_block" && p.object == "blue_block") {
        const std::string s = script_.front();
        script_.pop_front();
        if (s.empty()) {
          a.note = "malformed reply";
        } else {
          a.code = rel::Code(s);
        }
      } else {
        for (size_t r = 0; r < p.feasible.size() && a.code < 0; ++r) {
          if (p.feasible[r]) a.code = static_cast<int>(r);
        }
      }
      out.push_back(a);
    }
    return out;
  }
  int calls = 0;

 private:
  std::deque<std::string> script_;
  VerifierFeatureConfig features_{16, 0.1};
};

TEST(CascadeMonitor, VerifierConfirmsOrRejectsEachFlagAndARejectedFlagKeepsTheOldRelation) {
  auto ltp = std::make_shared<ScriptedLtp>(std::deque<std::string>{"apart", "on", "on", "on", "on", "in"});
  auto verifier = std::make_shared<ScriptedVerifier>(std::deque<std::string>{"apart", "", "on", "over"});
  auto monitor = MakeCascadeMonitor(ltp, verifier, 1);
  EXPECT_EQ(monitor->mode(), "cascade");
  const auto views = testing::TwoBlockViews();
  const auto instances = testing::PerceiveTwoBlocks(views);
  const int apart = rel::Code("apart"), on = rel::Code("on");
  struct Expect {
    int code, calls;
    size_t changes;
  };
  // 1: first sight, no flag. 2: flag apart -> on, verifier says apart: rejected. 3: flag again,
  // no answer: rejected. 4: flag, confirmed. 5: no flag. 6: flag on -> in, verifier says over:
  // rejected, keeps on.
  const std::vector<Expect> expect = {{apart, 0, 0}, {apart, 1, 0}, {apart, 1, 0}, {on, 1, 1}, {on, 0, 0}, {on, 1, 0}};
  for (size_t k = 0; k < expect.size(); ++k) {
    const RelationCheck check = monitor->Check(views, instances, 0.08);
    SCOPED_TRACE("check " + std::to_string(k + 1));
    EXPECT_EQ(check.CodeOf("red_block", "blue_block"), expect[k].code);
    EXPECT_EQ(check.verifier_calls, expect[k].calls);
    EXPECT_DOUBLE_EQ(check.modelled_compute_s, 2.0 * expect[k].calls);
    ASSERT_EQ(check.changes.size(), expect[k].changes);
    EXPECT_GE(check.measured_compute_s, 0.0);
    if (k == 1) {
      EXPECT_EQ(check.events.back(), "verifier rejects flag (red_block, apart -> on, blue_block): answer apart");
    }
    if (k == 2) {
      EXPECT_NE(check.events.back().find("answer none (malformed reply)"), std::string::npos);
    }
    if (k == 3) {
      EXPECT_EQ(check.changes[0].from, apart);
      EXPECT_EQ(check.changes[0].to, on);
      EXPECT_EQ(check.events.back(), "verifier confirms flag (red_block, apart -> on, blue_block)");
    }
  }
  EXPECT_EQ(verifier->calls, 4);
  // Reset forgets every pair: the next check is a first sight again, with no call.
  monitor->Reset();
}

TEST(CascadeMonitor, ARejectedChangeIsNotAskedAgainDuringTheBackoff) {
  auto ltp = std::make_shared<ScriptedLtp>(std::deque<std::string>{"apart", "on", "on", "on", "on", "in"});
  auto verifier = std::make_shared<ScriptedVerifier>(std::deque<std::string>{"apart", "on", "in"});
  CascadeOptions options;
  options.reject_backoff_checks = 2;
  auto monitor = MakeCascadeMonitor(ltp, verifier, options);
  const auto views = testing::TwoBlockViews();
  const auto instances = testing::PerceiveTwoBlocks(views);
  const int apart = rel::Code("apart"), on = rel::Code("on"), in = rel::Code("in");
  // 1: first sight. 2: flag apart -> on, rejected. 3, 4: the same flag, not asked (back-off).
  // 5: asked again, confirmed. 6: another change (on -> in) is asked at once, confirmed.
  const std::vector<int> codes = {apart, apart, apart, apart, on, in};
  const std::vector<int> calls = {0, 1, 0, 0, 1, 1};
  for (size_t k = 0; k < codes.size(); ++k) {
    SCOPED_TRACE("check " + std::to_string(k + 1));
    const RelationCheck check = monitor->Check(views, instances, 0.08);
    EXPECT_EQ(check.CodeOf("red_block", "blue_block"), codes[k]);
    EXPECT_EQ(check.verifier_calls, calls[k]);
    if (k == 2 || k == 3) {
      EXPECT_TRUE(check.events.empty()) << check.events.front();
    }
  }
  EXPECT_EQ(verifier->calls, 3);
}

TEST(CascadeMonitor, WithVerifierCorrectsAThirdAnswerBecomesTheChange) {
  auto ltp = std::make_shared<ScriptedLtp>(std::deque<std::string>{"apart", "over", "over", "apart"});
  auto verifier = std::make_shared<ScriptedVerifier>(std::deque<std::string>{"on", "apart"});
  CascadeOptions o;
  o.verifier_corrects = true;
  auto monitor = MakeCascadeMonitor(ltp, verifier, o);
  const auto views = testing::TwoBlockViews();
  const auto instances = testing::PerceiveTwoBlocks(views);
  monitor->Check(views, instances, 0.08);  // apart, first sight
  // LTP flags apart -> over, the verifier sees on: the change is apart -> on.
  RelationCheck c = monitor->Check(views, instances, 0.08);
  ASSERT_EQ(c.changes.size(), 1u);
  EXPECT_EQ(c.changes[0].from, rel::Code("apart"));
  EXPECT_EQ(c.changes[0].to, rel::Code("on"));
  EXPECT_EQ(c.CodeOf("red_block", "blue_block"), rel::Code("on"));
  EXPECT_EQ(c.events.back(), "verifier corrects flag (red_block, apart -> over, blue_block) to on");
  // LTP flags on -> over, the verifier answers apart: corrected again, on -> apart.
  c = monitor->Check(views, instances, 0.08);
  ASSERT_EQ(c.changes.size(), 1u);
  EXPECT_EQ(c.changes[0].to, rel::Code("apart"));
  // LTP now agrees (apart): no flag, no call.
  c = monitor->Check(views, instances, 0.08);
  EXPECT_EQ(c.verifier_calls, 0);
  EXPECT_EQ(c.CodeOf("red_block", "blue_block"), rel::Code("apart"));
}

// An LTP with no opinion: every logit 0, so each feasible relation has the same probability and
// the argmax is the first feasible one (on, for two objects).
class UnsureLtp final : public LtpPredictor {
 public:
  std::vector<float> Logits(const LtpInput& input) override {
    const int n = input.size(), R = static_cast<int>(rel::Vocabulary().size());
    return std::vector<float>(static_cast<size_t>(n) * n * R, 0.f);
  }
  const LtpConfig& config() const override { return config_; }
  const learning::CheckpointMeta& meta() const override { return meta_; }
  int64_t num_parameters() const override { return 0; }

 private:
  LtpConfig config_;
  learning::CheckpointMeta meta_;
};

TEST(CascadeMonitor, ADoubtfulLtpAsksTheVerifierWithoutAFlag) {
  auto verifier = std::make_shared<ScriptedVerifier>(std::deque<std::string>{"on", "apart", ""});
  CascadeOptions o;
  o.doubt_probability = 0.5;  // the unsure LTP gives its current relation 1/4
  auto monitor = MakeCascadeMonitor(std::make_shared<UnsureLtp>(), verifier, o);
  const auto views = testing::TwoBlockViews();
  const auto instances = testing::PerceiveTwoBlocks(views);
  RelationCheck c = monitor->Check(views, instances, 0.08);  // first sight: on, no call
  EXPECT_EQ(c.verifier_calls, 0);
  c = monitor->Check(views, instances, 0.08);  // both pairs doubted; the verifier agrees: on
  EXPECT_EQ(c.verifier_calls, 2);
  EXPECT_TRUE(c.changes.empty());
  c = monitor->Check(views, instances, 0.08);  // the verifier sees apart: a change without a flag
  ASSERT_EQ(c.changes.size(), 1u);
  EXPECT_EQ(c.changes[0].from, rel::Code("on"));
  EXPECT_EQ(c.changes[0].to, rel::Code("apart"));
  EXPECT_EQ(c.CodeOf("red_block", "blue_block"), rel::Code("apart"));
  // Now the LTP's argmax (on) differs from the current relation (apart): a real flag, rejected
  // by no answer; the pair keeps apart.
  c = monitor->Check(views, instances, 0.08);
  EXPECT_EQ(c.CodeOf("red_block", "blue_block"), rel::Code("apart"));
  // Off by default: the same LTP never calls the verifier once its relations are set.
  auto plain = MakeCascadeMonitor(std::make_shared<UnsureLtp>(), verifier, CascadeOptions{});
  plain->Check(views, instances, 0.08);
  EXPECT_EQ(plain->Check(views, instances, 0.08).verifier_calls, 0);
}

TEST(VerifierMonitor, EveryPairIsOneCallAtEveryCheckAndTheAnswerIsTheRelation) {
  auto verifier = std::make_shared<ScriptedVerifier>(std::deque<std::string>{"apart", "on", "", "on", "apart"});
  auto monitor = MakeVerifierMonitor(verifier);
  EXPECT_EQ(monitor->mode(), "only_verifier");
  const auto views = testing::TwoBlockViews();
  const auto instances = testing::PerceiveTwoBlocks(views);
  const int apart = rel::Code("apart"), on = rel::Code("on");
  const std::vector<int> expect_code = {apart, on, on, on, apart};
  const std::vector<size_t> expect_changes = {0, 1, 0, 0, 1};
  for (size_t k = 0; k < expect_code.size(); ++k) {
    const RelationCheck check = monitor->Check(views, instances, 0.08);
    SCOPED_TRACE("check " + std::to_string(k + 1));
    // Both ordered pairs of the two blocks are checked.
    EXPECT_EQ(check.table.size(), 2u);
    EXPECT_EQ(check.verifier_calls, 2);
    EXPECT_DOUBLE_EQ(check.modelled_compute_s, 4.0);
    EXPECT_EQ(check.CodeOf("red_block", "blue_block"), expect_code[k]);
    EXPECT_EQ(check.changes.size(), expect_changes[k]);
  }
  EXPECT_EQ(verifier->calls, 10);
}

TEST(VerifierMonitors, RefuseMissingModels) {
  EXPECT_THROW(MakeVerifierMonitor(nullptr), std::invalid_argument);
  auto verifier = std::make_shared<ScriptedVerifier>(std::deque<std::string>{});
  EXPECT_THROW(MakeCascadeMonitor(nullptr, verifier, 1), std::invalid_argument);
  auto ltp = std::make_shared<ScriptedLtp>(std::deque<std::string>{});
  EXPECT_THROW(MakeCascadeMonitor(ltp, nullptr, 1), std::invalid_argument);
}

}  // namespace
}  // namespace tts::relation
