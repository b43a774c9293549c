// The `tts` controller: a plug-in that is not privileged and is never handed the simulator's
// state (a wrapper checks what the runner passes), reads its settings strictly (the YAML file
// states the defaults; overrides land in the effective settings; unknown keys and bad values are
// refused naming the key), and with the committed checkpoints runs a closed-loop episode that
// gives the same trace and the same actions for the same seed.

#include <filesystem>
#include <cmath>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include <gtest/gtest.h>

#include "common/config/data_path.h"
#include "common/config/fields.h"
#include "controllers/registry.h"
#include "controllers/tts/tts_controller.h"
#include "controllers/tts/tts_options.h"
#include "harness/episode/episode_runner.h"
#include "scenarios/scenario_spec.h"

namespace tts::controllers::tts_loop {
namespace {

namespace fs = std::filesystem;

// Forwards to the controller and remembers whether the runner ever handed it ground truth.
class GroundTruthProbe final : public Controller {
 public:
  explicit GroundTruthProbe(Controller* inner) : inner_(inner) {}
  ControllerSpecs specs() const override { return inner_->specs(); }
  void Reset(const EpisodeInfo& e, const GroundTruth* gt) override {
    saw_ground_truth = saw_ground_truth || gt != nullptr;
    inner_->Reset(e, gt);
  }
  Action Step(const Observation& o, StepReport* r) override {
    saw_labels = saw_labels || !o.segmentation_labels.empty();
    ++steps;
    const Action a = inner_->Step(o, r);
    for (int i = 0; i < 3; ++i) actions.push_back(a.base_T_tcp_target.translation()[i]);
    actions.push_back(a.gripper_width_m);
    return a;
  }
  bool saw_ground_truth = false, saw_labels = false;
  int steps = 0;
  std::vector<double> actions;  // every step's TCP target position and opening

 private:
  Controller* inner_;
};

std::string Slurp(const fs::path& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

metrics::ResultRecord RunShort(const std::string& setting, Controller* controller, const std::string& trace,
                               double time_limit_s) {
  scenarios::ScenarioSpec spec =
      scenarios::LoadScenario(config::ResolveDataPath("scenarios/settings/" + setting + ".yaml"));
  spec.time_limit_s = time_limit_s;
  episode::RunOptions options;
  options.trace_path = trace;
  return episode::RunEpisode(spec, spec.EpisodeSeed(0), controller, options);
}

TEST(TtsController, TheConfigFileStatesTheDefaults) {
  const TtsOptions from_file =
      ReadTtsOptions(config::ConfigNode::LoadWithOverrides(config::ResolveDataPath("controllers/configs/tts.yaml"), {}));
  EXPECT_EQ(config::DumpFields(from_file), config::DumpFields(TtsOptions{}));
}

TEST(TtsController, OverridesLandInTheSettingsAndUnknownKeysAreRefused) {
  const ConfiguredController made = MakeConfiguredController("tts", {"", {"ensemble=false", "relation_mode=only_ltp"}});
  EXPECT_EQ(made.settings["ensemble"], false);
  EXPECT_EQ(made.settings["relation_mode"], "only_ltp");
  EXPECT_EQ(made.settings["policy_checkpoint"], "controllers/checkpoints/policy_anchored.pt");
  auto error = [](const std::vector<std::string>& overrides) {
    try {
      MakeConfiguredController("tts", {"", overrides});
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error({"ensemble_k=3"}).find("ensemble_k"), std::string::npos) << error({"ensemble_k=3"});
  EXPECT_NE(error({"ensemble_m=-1"}).find("ensemble_m"), std::string::npos);
  EXPECT_NE(error({"variant=clever"}).find("variant"), std::string::npos);
  EXPECT_NE(error({"look_again_s=-1"}).find("look_again_s"), std::string::npos);
  EXPECT_NE(error({"grasp_across_long_above=2"}).find("grasp_across_long_above"), std::string::npos);
  EXPECT_NE(error({"policy_checkpoint=nowhere.pt"}).find("nowhere.pt"), std::string::npos);
}

TEST(TtsController, IsNotPrivilegedAndNeverSeesTheSimulator) {
  const ConfiguredController made = MakeConfiguredController("tts", {"", {}});
  const ControllerSpecs s = made.controller->specs();
  EXPECT_EQ(s.name, "tts");
  EXPECT_FALSE(s.privileged);
  EXPECT_TRUE(s.needs_segmentation);
  EXPECT_EQ(s.camera_width, 128);
  GroundTruthProbe probe(made.controller.get());
  const metrics::ResultRecord r = RunShort("ss_seen", &probe, "", 2.0);
  EXPECT_FALSE(probe.saw_ground_truth);
  EXPECT_TRUE(probe.saw_labels);  // the perception stand-in's nouns
  // 2 s at 15 Hz, less the steps the modelled verifier calls hold the robot (the cascade).
  EXPECT_GE(probe.steps, 20);
  EXPECT_LE(probe.steps, 31);
  EXPECT_FALSE(r.privileged);
  EXPECT_EQ(r.outcome, "time_limit") << r.failure_reason;
}

TEST(TtsController, TheSameSeedGivesTheSameTrace) {
  const fs::path dir = fs::temp_directory_path() / ("tts_controller_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::string traces[2];
  std::vector<double> actions[2];
  for (int i = 0; i < 2; ++i) {
    const ConfiguredController made = MakeConfiguredController("tts", {"", {}});
    GroundTruthProbe probe(made.controller.get());
    const fs::path trace = dir / ("trace" + std::to_string(i) + ".jsonl");
    RunShort("dpp_seen", &probe, trace.string(), 4.0);
    traces[i] = Slurp(trace);
    actions[i] = probe.actions;
  }
  EXPECT_GT(traces[0].size(), 1000u);
  EXPECT_EQ(traces[0], traces[1]);
  // The actions too, bit for bit (the trace holds no per-step actions); and the arm moved.
  ASSERT_EQ(actions[0].size(), actions[1].size());
  EXPECT_EQ(actions[0], actions[1]);
  ASSERT_GT(actions[0].size(), 8u);
  const double moved = std::hypot(actions[0][actions[0].size() - 4] - actions[0][0],
                                  actions[0][actions[0].size() - 3] - actions[0][1]);
  EXPECT_GT(moved, 0.005) << "the policy's targets did not move in 4 s";
  EXPECT_NE(traces[0].find("\"subgoal\""), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tts::controllers::tts_loop
