// Scene files: the default one loads as documented; bad ones are refused with the file, the
// key and what was expected.

#include "harness/world/scene_config.h"

#include <fstream>

#include <gtest/gtest.h>

#include "common/config/data_path.h"
#include "common/config/yaml_config.h"

namespace tts::world {
namespace {

TEST(SceneConfig, DefaultSceneLoads) {
  const SceneConfig s = LoadSceneConfig(config::ResolveDataPath("scenarios/scenes/default.yaml"));
  EXPECT_EQ(s.objects.size(), 6u);
  EXPECT_EQ(s.objects[0].name, "red_cube");
  EXPECT_EQ(s.objects[0].geometry.type, robots::Geometry::Type::kBox);
  EXPECT_DOUBLE_EQ(s.objects[0].mass_kg, 0.1);
  EXPECT_EQ(s.cameras.front().width, 1280);
  EXPECT_NEAR(s.initial_joints[3], -2.3561944902, 1e-9);
  EXPECT_NEAR(s.world.physics.time_step_s, 1.0 / 240, 1e-12);
}

std::string WriteScene(const std::string& name, const std::string& objects_yaml) {
  const std::string path = ::testing::TempDir() + "/" + name + ".yaml";
  std::ofstream(path)
      << "robot:\n  urdf: robots/franka_panda/panda.urdf\n  joints: [0, -0.78, 0, -2.35, 0, 1.57, 0.78]\n"
      << objects_yaml;
  return path;
}

void ExpectRefused(const std::string& name, const std::string& yaml, const std::string& key,
                   const std::string& expected) {
  const std::string path = WriteScene(name, yaml);
  try {
    LoadSceneConfig(path);
    FAIL() << name << " was accepted";
  } catch (const config::ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(path), std::string::npos) << m;
    EXPECT_NE(m.find(key), std::string::npos) << m;
    EXPECT_NE(m.find(expected), std::string::npos) << m;
  }
}

TEST(SceneConfig, BadScenesNameTheFileKeyAndExpectation) {
  ExpectRefused("shape", "objects:\n  - {name: a, shape: blob, position: [0,0,0]}\n", "objects[0].shape",
                "box, sphere");
  ExpectRefused("mass", "objects:\n  - {name: a, shape: sphere, radius: 0.02, mass: heavy, position: [0,0,0]}\n",
                "objects[0].mass", "a number");
  ExpectRefused("position", "objects:\n  - {name: a, shape: sphere, radius: 0.02, position: [0,0]}\n",
                "objects[0].position", "3 numbers");
  ExpectRefused("radius", "objects:\n  - {name: a, shape: sphere, radius: -1, position: [0,0,0]}\n",
                "objects[0].radius", "positive");
  ExpectRefused("typo", "objects:\n  - {name: a, shape: sphere, radius: 0.02, positon: [0,0,0]}\n",
                "objects[0].positon", "expected one of");
  ExpectRefused("twice",
                "objects:\n  - {name: a, shape: sphere, radius: 0.02, position: [0,0,0]}\n"
                "  - {name: a, shape: sphere, radius: 0.02, position: [0,0,1]}\n",
                "objects[1].name", "not used by another");
  ExpectRefused("missing", "objects:\n  - {name: a, shape: box, position: [0,0,0]}\n", "objects[0].size", "missing");
  ExpectRefused("yaml", "objects: [\n", "", "not valid YAML");
}

TEST(SceneConfig, MissingFileIsAnError) {
  EXPECT_THROW(LoadSceneConfig("/nonexistent/scene.yaml"), config::ConfigError);
}

}  // namespace
}  // namespace tts::world
