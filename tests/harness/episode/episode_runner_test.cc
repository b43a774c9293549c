// The episode runner: same seed, same trace; the idle controller never succeeds; modelled
// compute time holds the robot while the clock runs; the safety layer sits between the
// controller and the arm.

#include "harness/episode/episode_runner.h"

#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include <gtest/gtest.h>

#include "common/config/data_path.h"
#include "controllers/idle/idle_controller.h"
#include "scenarios/scenario_spec.h"

namespace tts::episode {
namespace {

scenarios::ScenarioSpec ShortScenario(const std::string& setting, double time_limit_s) {
  scenarios::ScenarioSpec spec =
      scenarios::LoadScenario(config::ResolveDataPath("scenarios/settings/" + setting + ".yaml"));
  spec.time_limit_s = time_limit_s;
  return spec;
}

std::string Slurp(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// Sleeps: reports 2 s of compute every step and checks that time advanced by it.
class SlowThinker final : public controllers::Controller {
 public:
  std::vector<double> step_times;
  controllers::ControllerSpecs specs() const override {
    controllers::ControllerSpecs s;
    s.name = "slow_thinker";
    return s;
  }
  void Reset(const controllers::EpisodeInfo&, const controllers::GroundTruth*) override {}
  controllers::Action Step(const controllers::Observation& o, controllers::StepReport* report) override {
    step_times.push_back(o.t_s);
    report->compute_time_s = 2.0;
    controllers::Action a;
    a.base_T_tcp_target = o.robot.base_T_tcp;
    a.gripper_width_m = o.robot.gripper_width_m;
    return a;
  }
};

// Throws on its third step.
class Crasher final : public controllers::Controller {
 public:
  controllers::ControllerSpecs specs() const override {
    controllers::ControllerSpecs s;
    s.name = "crasher";
    return s;
  }
  void Reset(const controllers::EpisodeInfo&, const controllers::GroundTruth*) override { steps_ = 0; }
  controllers::Action Step(const controllers::Observation& o, controllers::StepReport*) override {
    if (++steps_ == 3) throw std::runtime_error("policy exploded");
    controllers::Action a;
    a.base_T_tcp_target = o.robot.base_T_tcp;
    return a;
  }

 private:
  int steps_ = 0;
};

// Dives for the table, then asks for NaN: every command the safety layer must clip or refuse.
class Diver final : public controllers::Controller {
 public:
  double min_tcp_z = 1e9;
  controllers::ControllerSpecs specs() const override {
    controllers::ControllerSpecs s;
    s.name = "diver";
    return s;
  }
  void Reset(const controllers::EpisodeInfo&, const controllers::GroundTruth*) override { steps_ = 0; }
  controllers::Action Step(const controllers::Observation& o, controllers::StepReport*) override {
    min_tcp_z = std::min(min_tcp_z, o.robot.base_T_tcp.translation().z());
    if (steps_ == 0) start_ = o.robot.base_T_tcp;
    controllers::Action a;
    // Straight down at 0.75 m/s from the start pose to 0.2 m under the table top.
    a.base_T_tcp_target = start_;
    a.base_T_tcp_target.translation().z() = std::max(-0.2, start_.translation().z() - 0.05 * steps_);
    if (++steps_ % 7 == 0) a.base_T_tcp_target.translation().x() = std::numeric_limits<double>::quiet_NaN();
    a.gripper_width_m = o.robot.gripper_width_m;
    return a;
  }

 private:
  int steps_ = 0;
  Eigen::Isometry3d start_ = Eigen::Isometry3d::Identity();
};

TEST(EpisodeRunner, TheSafetyLayerClipsAndRefusesAndTheTraceSaysSo) {
  Diver diver;
  RunOptions o;
  o.trace_path = ::testing::TempDir() + "/diver.jsonl";
  RunEpisode(ShortScenario("ss_seen", 4.0), 0, &diver, o);
  const std::string trace = Slurp(o.trace_path);
  EXPECT_NE(trace.find("\"clipped_table\""), std::string::npos);
  EXPECT_NE(trace.find("\"refused_non_finite\""), std::string::npos);
  // The observations it got never had the TCP under the table plane (z = 0).
  EXPECT_GE(diver.min_tcp_z, 0.0);
  EXPECT_LT(diver.min_tcp_z, 0.02);  // it did get down to the keep-out
}

TEST(EpisodeRunner, AControllerThatThrowsEndsTheEpisodeAsAnErrorNotACrash) {
  Crasher crasher;
  const metrics::ResultRecord r = RunEpisode(ShortScenario("ss_seen", 5.0), 0, &crasher, {});
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.outcome, "error");
  EXPECT_NE(r.error.find("policy exploded"), std::string::npos) << r.error;
  EXPECT_NO_THROW(metrics::ValidateResult(r));
}

TEST(EpisodeRunner, SameSeedSameTraceDifferentSeedDifferentTrace) {
  const scenarios::ScenarioSpec spec = ShortScenario("ss_seen", 2.0);
  const std::string dir = ::testing::TempDir();
  auto run = [&](uint64_t seed, const std::string& name) {
    controllers::IdleController idle;
    RunOptions o;
    o.trace_path = dir + "/" + name;
    RunEpisode(spec, seed, &idle, o);
    return Slurp(o.trace_path);
  };
  const std::string a = run(7, "a.jsonl"), b = run(7, "b.jsonl"), c = run(8, "c.jsonl");
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(EpisodeRunner, IdleRunsOutOfTimeAndSaysWhy) {
  controllers::IdleController idle;
  const metrics::ResultRecord r = RunEpisode(ShortScenario("dpp_seen", 1.5), 3, &idle, {});
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.outcome, "time_limit");
  EXPECT_NE(r.failure_reason.find("time limit"), std::string::npos) << r.failure_reason;
  EXPECT_NEAR(r.sim_time_s, 1.5, 0.1);
  EXPECT_EQ(r.family, "dpp");
  EXPECT_FALSE(r.privileged);
  EXPECT_GT(r.subgoals_total, 0);
  EXPECT_NO_THROW(metrics::ValidateResult(r));
}

TEST(EpisodeRunner, ModelledComputeTimeAdvancesTheClock) {
  SlowThinker thinker;
  RunEpisode(ShortScenario("ss_seen", 7.0), 1, &thinker, {});
  ASSERT_GE(thinker.step_times.size(), 3u);
  for (size_t i = 1; i < thinker.step_times.size(); ++i)
    EXPECT_NEAR(thinker.step_times[i] - thinker.step_times[i - 1], 2.0 + 1.0 / 15, 0.01);
}

}  // namespace
}  // namespace tts::episode
