// Data collection: what the default seeds cover, a real robot and human collection read back,
// resuming after a kill, and requests that are refused.

#include "harness/collect/collection.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>

#include "common/config/data_path.h"
#include "harness/dataset/dataset_reader.h"
#include "harness/eval/sweep.h"
#include "scenarios/scenario_spec.h"
#include "scenarios/task.h"

namespace tts::collect {
namespace {

namespace fs = std::filesystem;
using dataset::Embodiment;

scenarios::ScenarioSpec Load(const std::string& name) { return scenarios::LoadScenario(eval::ScenarioPath(name)); }

uint64_t AttemptSeed(const scenarios::ScenarioSpec& spec, int a) {
  return spec.base_seed + kCollectionSeedOffset + static_cast<uint64_t>(a);
}

std::string TempDir(const std::string& name) {
  const std::string dir = ::testing::TempDir() + "/collection_test_" + std::to_string(::getpid()) + "_" + name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// The paper's point: the human videos hold variations the robot demos lack. Checked on the
// episodes the default collection draws (robot: the first 30 seeds of *_seen; human: the first
// 50 of *_human), by drawing their tasks.
TEST(CollectionSeeds, HumanVideosCoverOrdersAndObjectsTheRobotDemosDoNot) {
  auto orders = [](const std::string& name, int n) {
    const scenarios::ScenarioSpec spec = Load(name);
    std::set<std::vector<std::string>> out;
    for (int a = 0; a < n; ++a) out.insert(scenarios::Task(spec, AttemptSeed(spec, a)).stacking_order());
    return out;
  };
  EXPECT_EQ(orders("ss_seen", DefaultEpisodes(Embodiment::kRobot)).size(), 1u);
  EXPECT_EQ(orders("ss_human", DefaultEpisodes(Embodiment::kHuman)).size(), 6u);  // every order

  auto objects = [](const std::string& name, int n) {
    const scenarios::ScenarioSpec spec = Load(name);
    std::set<std::string> kinds;
    for (int a = 0; a < n; ++a) {
      const scenarios::Task task(spec, AttemptSeed(spec, a));
      for (const scenarios::TaskObject& o : task.objects()) kinds.insert(o.spec.name);
    }
    return kinds;
  };
  const std::set<std::string> robot = objects("dpp_seen", DefaultEpisodes(Embodiment::kRobot));
  const std::set<std::string> human = objects("dpp_human", DefaultEpisodes(Embodiment::kHuman));
  for (const char* unseen : {"corn", "red_tomato"}) {
    EXPECT_EQ(robot.count(unseen), 0u) << unseen;
    EXPECT_EQ(human.count(unseen), 1u) << unseen;
  }
  EXPECT_EQ(human.count("bitter_melon"), 1u);
  EXPECT_EQ(human.count("pink_cube"), 1u);  // the cubes specification too

  auto frog_counts = [](const std::string& name, int n) {
    const scenarios::ScenarioSpec spec = Load(name);
    std::set<int> counts;
    for (int a = 0; a < n; ++a) {
      int frogs = 0;
      const scenarios::Task task(spec, AttemptSeed(spec, a));
      for (const scenarios::TaskObject& o : task.objects()) frogs += o.role == scenarios::TaskObject::Role::kFrog;
      counts.insert(frogs);
    }
    return counts;
  };
  const std::set<int> robot_frogs = frog_counts("dsb_seen", DefaultEpisodes(Embodiment::kRobot));
  const std::set<int> human_frogs = frog_counts("dsb_human", DefaultEpisodes(Embodiment::kHuman));
  EXPECT_GE(*robot_frogs.begin(), 3);
  EXPECT_LE(*robot_frogs.rbegin(), 5);
  EXPECT_EQ(human_frogs.count(2), 1u);
  EXPECT_EQ(human_frogs.count(6), 1u);
}

TEST(Collection, RobotDemosAndHumanVideosAreStoredAsDocumented) {
  const std::string dir = TempDir("both");
  CollectOptions robot;
  robot.scenario = "ss_seen";
  robot.embodiment = Embodiment::kRobot;
  robot.episodes = 2;
  robot.annotated = 1;
  robot.jobs = 2;
  robot.out = dir + "/ss_robot.h5";
  const CollectSummary rs = RunCollection(robot);
  EXPECT_EQ(rs.stored, 2);
  EXPECT_GT(rs.sim_time_s, 10.0);

  CollectOptions human = robot;
  human.scenario = "ss_human";
  human.embodiment = Embodiment::kHuman;
  human.out = dir + "/ss_human.h5";
  EXPECT_EQ(RunCollection(human).stored, 2);
  EXPECT_FALSE(fs::exists(robot.out + ".parts"));
  // Rerun: nothing to do. Another request into the same file: refused, naming what differs.
  EXPECT_EQ(RunCollection(human).stored_before, 2);
  CollectOptions other = human;
  other.image_width = other.image_height = 64;
  try {
    RunCollection(other);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("image_size"), std::string::npos) << e.what();
  }

  for (const std::string& path : {robot.out, human.out}) {
    const dataset::DatasetReader r(path);
    ASSERT_EQ(r.demos().size(), 2u) << path;
    const bool is_robot = path == robot.out;
    const scenarios::ScenarioSpec spec = Load(is_robot ? "ss_seen" : "ss_human");
    for (const dataset::DemoInfo& d : r.demos()) {
      SCOPED_TRACE(path + " " + d.name);
      EXPECT_EQ(d.spec.embodiment, is_robot ? Embodiment::kRobot : Embodiment::kHuman);
      EXPECT_EQ(d.spec.seed, AttemptSeed(spec, d.index));  // no failures expected on ss
      EXPECT_EQ(d.spec.annotated, d.index == 0);
      EXPECT_EQ(d.spec.width, 128);
      EXPECT_GT(d.num_samples, 100);
      // Stacking three blocks: at least the two "on" changes of the goal.
      int on = 0;
      for (const dataset::Transition& t : d.transitions) on += t.relation_to == "on";
      EXPECT_GE(on, 2);
      const std::vector<dataset::SegmentTracks> tracks = r.ReadTracks(d);
      EXPECT_EQ(tracks.size(), d.transitions.size());
      int with_points = 0;
      for (const dataset::SegmentTracks& st : tracks) with_points += st.third_person.points > 0;
      EXPECT_GE(with_points, static_cast<int>(tracks.size()) / 2);
      const dataset::Sample first = r.ReadSample(d, 0);
      EXPECT_EQ(first.action.has_value(), is_robot);
      if (!is_robot) {
        EXPECT_TRUE(first.joint_pos_rad.isZero());  // a human has no joints to record
      }
      // The last frame's table has the drawn order's two "on" relations.
      const std::vector<std::string> order = scenarios::Task(spec, d.spec.seed).stacking_order();
      const dataset::Sample last = r.ReadSample(d, d.num_samples - 1);
      for (size_t i = 1; i < order.size(); ++i) {
        bool found = false;
        for (size_t p = 0; p < d.spec.relation_pairs.size(); ++p)
          found |= d.spec.relation_pairs[p].subject == order[i] && d.spec.relation_pairs[p].object == order[i - 1] &&
                   d.spec.relation_vocabulary[static_cast<size_t>(last.relations[p])] == "on";
        EXPECT_TRUE(found) << order[i] << " on " << order[i - 1];
      }
    }
  }
}

pid_t StartCollect(const std::string& out, const std::string& log) {
  const pid_t pid = fork();
  if (pid == 0) {
    freopen(log.c_str(), "w", stderr);
    freopen("/dev/null", "w", stdout);
    execl(TTS_BINARY, TTS_BINARY, "collect", "--scenario", "ss_seen", "--embodiment", "robot", "--episodes", "3",
          "--jobs", "2", "--out", out.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

bool Contains(const std::string& file, const std::string& text) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str().find(text) != std::string::npos;
}

TEST(Collection, KilledMidRunAndRerunStoresTheSameDemosOnce) {
  const std::string dir = TempDir("kill");
  const std::string out = dir + "/ss.h5";
  const std::string log = dir + "/first.log";
  const pid_t first = StartCollect(out, log);
  // Kill it once the first demo is merged (its progress line), while the third still runs.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(180);
  while (!Contains(log, "[1/3]") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  kill(first, SIGKILL);
  int status = 0;
  waitpid(first, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the collection finished before it could be killed";

  const pid_t second = StartCollect(out, dir + "/second.log");
  waitpid(second, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << [&] {
    std::ifstream in(dir + "/second.log");
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }();
  const dataset::DatasetReader r(out);
  ASSERT_EQ(r.demos().size(), 3u);
  const scenarios::ScenarioSpec spec = Load("ss_seen");
  for (const dataset::DemoInfo& d : r.demos()) EXPECT_EQ(d.spec.seed, AttemptSeed(spec, d.index));
  EXPECT_EQ(r.DataAttr("attempts"), std::optional<int64_t>(3));
  EXPECT_FALSE(fs::exists(out + ".parts"));
}

TEST(Collection, RequestsThatCannotBeCollectedAreRefusedBeforeAnythingRuns) {
  const std::string dir = TempDir("refused");
  CollectOptions o;
  o.out = dir + "/x.h5";
  o.episodes = 1;
  o.scenario = "ss_unseen";  // robot demos: seen settings only
  EXPECT_THROW(RunCollection(o), std::invalid_argument);
  o.scenario = "dpp_perturbed";
  o.embodiment = Embodiment::kHuman;
  EXPECT_THROW(RunCollection(o), std::invalid_argument);
  EXPECT_FALSE(fs::exists(o.out));

  // An existing file that is not a dataset, or one of another request, is never overwritten.
  std::ofstream(o.out) << "not HDF5\n";
  o.scenario = "ss_human";
  try {
    RunCollection(o);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(o.out), std::string::npos) << e.what();
  }
  std::ifstream in(o.out);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "not HDF5");
}

TEST(Collection, AnEditedScenarioFileIsAnotherCollection) {
  const std::string dir = TempDir("edited");
  const std::string scenario = dir + "/ss.yaml";
  fs::copy_file(config::ResolveDataPath("scenarios/settings/ss_seen.yaml"), scenario);
  CollectOptions o;
  o.out = dir + "/ss.h5";
  o.scenario = scenario;
  o.episodes = 1;
  ASSERT_EQ(RunCollection(o).stored, 1);
  std::ofstream(scenario, std::ios::app) << "# edited\n";
  o.episodes = 2;
  try {
    RunCollection(o);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("another version of " + scenario), std::string::npos) << e.what();
  }
  EXPECT_EQ(dataset::DatasetReader(o.out).demos().size(), 1u);
}

TEST(Collection, CliGivesOneLineAndExitCode2ForAFileItCannotAppendTo) {
  const std::string dir = TempDir("cli");
  const std::string out = dir + "/broken.h5";
  std::ofstream(out) << "not HDF5\n";
  const std::string log = dir + "/stderr.txt";
  const std::string command =
      std::string(TTS_BINARY) + " collect --scenario ss_seen --episodes 1 --out " + out + " 2> " + log;
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  std::ifstream in(log);
  std::string first, second;
  std::getline(in, first);
  EXPECT_NE(first.find(out), std::string::npos) << first;
  EXPECT_FALSE(std::getline(in, second)) << second;
}

}  // namespace
}  // namespace tts::collect
