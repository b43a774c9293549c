// A result record holds what it takes to rerun its episode: the scenario, scene and physics
// texts, the controller with its effective settings, and the seed. Rerun from the record alone
// (it goes through JSON, its texts are written into a fresh data root and the run reads only
// that root), the episode gives the same trace byte for byte.
//
// The record names two more inputs by path only, so they are copied from the checkout into
// the fresh root: the robot's URDF (the scene's robot.urdf) and the safety limits
// (robots/safety/panda_safety.yaml, RunOptions::safety_limits_path's default).

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "common/config/data_path.h"
#include "common/config/text_file.h"
#include "controllers/registry.h"
#include "harness/episode/episode_runner.h"
#include "harness/world/scene_config.h"
#include "metrics/result_record.h"
#include "scenarios/scenario_spec.h"

namespace tts::episode {
namespace {

namespace fs = std::filesystem;

void Write(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

// TTS_DATA_DIR set for the scope, the old value back after.
class DataRootScope {
 public:
  explicit DataRootScope(const std::string& root) {
    if (const char* old = std::getenv("TTS_DATA_DIR")) old_ = old;
    setenv("TTS_DATA_DIR", root.c_str(), 1);
  }
  ~DataRootScope() {
    if (old_.empty())
      unsetenv("TTS_DATA_DIR");
    else
      setenv("TTS_DATA_DIR", old_.c_str(), 1);
  }

 private:
  std::string old_;
};

metrics::ResultRecord RunWith(const scenarios::ScenarioSpec& spec, uint64_t seed, const std::string& controller,
                              const std::string& config_file, const std::string& trace) {
  controllers::ConfiguredController made = controllers::MakeConfiguredController(controller, {config_file, {}});
  RunOptions run;
  run.trace_path = trace;
  run.controller_config_path = config_file;
  run.controller_settings = made.settings;
  return RunEpisode(spec, seed, made.controller.get(), run);
}

TEST(RerunFromRecord, TheRecordAloneGivesTheSameTrace) {
  const fs::path dir = fs::path(::testing::TempDir()) / "rerun_from_record";
  fs::remove_all(dir);
  fs::create_directories(dir);

  // The original run, on the checkout's files; its record through JSON.
  const metrics::ResultRecord original =
      RunWith(scenarios::LoadScenario(config::ResolveDataPath("scenarios/settings/dsb_perturbed.yaml")), 3, "expert",
              "", (dir / "original.jsonl").string());
  ASSERT_TRUE(original.success) << original.failure_reason;
  const metrics::ResultRecord record = metrics::ResultFromJson(metrics::ToJson(original), "<record>");
  const nlohmann::ordered_json& c = record.resolved_config;

  // The two inputs the record names by path only, read from the checkout.
  const std::string scene_file = c["scene"]["file"].get<std::string>();
  const world::SceneConfig scene = world::LoadSceneConfig(config::ResolveDataPath(scene_file));
  const std::string urdf = fs::relative(scene.world.robot_urdf, config::DataRoot()).string();
  const std::string safety = "robots/safety/panda_safety.yaml";
  const std::string urdf_text = config::ReadTextFile(config::ResolveDataPath(urdf));
  const std::string safety_text = config::ReadTextFile(config::ResolveDataPath(safety));

  // A data root made from the record's texts (and those two); from here on every data path
  // resolves into it.
  const fs::path root = dir / "root";
  const fs::path scenario_path = root / "rerun" / (c["scenario"]["name"].get<std::string>() + ".yaml");
  metrics::ResultRecord rerun;
  {
    const DataRootScope scope(root.string());
    Write(root / scene_file, c["scene"]["yaml"].get<std::string>());
    const std::string physics_path = world::ScenePhysicsPath((root / scene_file).string());
    ASSERT_EQ(physics_path.rfind(root.string(), 0), 0u) << physics_path << " is outside the fresh root";
    Write(physics_path, c["physics"]["yaml"].get<std::string>());
    Write(scenario_path, c["scenario"]["yaml"].get<std::string>());
    Write(dir / "controller.yaml", c["controller"]["settings"].dump(2));  // JSON is YAML
    Write(root / urdf, urdf_text);
    Write(root / safety, safety_text);
    rerun = RunWith(scenarios::LoadScenario(scenario_path.string()), record.seed, record.controller,
                    (dir / "controller.yaml").string(), (dir / "rerun.jsonl").string());
  }
  EXPECT_EQ(config::ReadTextFile((dir / "rerun.jsonl").string()),
            config::ReadTextFile((dir / "original.jsonl").string()));
  EXPECT_EQ(rerun.success, record.success);
  EXPECT_EQ(rerun.sim_time_s, record.sim_time_s);
  for (const char* part : {"scenario", "scene", "physics"})
    EXPECT_EQ(rerun.resolved_config[part]["yaml"], c[part]["yaml"]) << part;
  EXPECT_EQ(rerun.resolved_config["controller"]["settings_hash"], c["controller"]["settings_hash"]);
}

}  // namespace
}  // namespace tts::episode
