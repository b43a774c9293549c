// tts eval killed mid-run and rerun: every episode completes, none is lost or doubled.

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>

#include "common/config/data_path.h"
#include "harness/eval/output_lock.h"
#include "metrics/result_record.h"

namespace tts {
namespace {

namespace fs = std::filesystem;

// A copy of ss_seen that ends after 3 s: idle episodes are then quick.
std::string ShortScenarioFile(const std::string& dir) {
  std::ifstream in(config::ResolveDataPath("scenarios/settings/ss_seen.yaml"));
  std::stringstream out;
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("time_limit_s:", 0) != 0) out << line << "\n";
  out << "time_limit_s: 3.0\n";
  const std::string path = dir + "/ss_short.yaml";
  std::ofstream(path) << out.str();
  return path;
}

// An empty folder under the test's temporary directory.
std::string FreshDir(const std::string& name) {
  const std::string dir = ::testing::TempDir() + "/" + name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

pid_t StartEval(const std::string& scenario, const std::string& out) {
  const pid_t pid = fork();
  if (pid == 0) {
    freopen("/dev/null", "w", stderr);
    execl(TTS_BINARY, TTS_BINARY, "eval", "--scenario", scenario.c_str(), "--controller", "idle", "--episodes", "6",
          "--jobs", "2", "--out", out.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

std::vector<fs::path> Files(const std::string& dir, const std::string& suffix) {
  std::vector<fs::path> out;
  if (!fs::exists(dir)) return out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.size() >= suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0 &&
        name.find(".trace.") == std::string::npos)
      out.push_back(e.path());
  }
  return out;
}

TEST(Sweep, KilledMidRunAndRerunCompletesEveryEpisodeOnce) {
  const std::string dir = FreshDir("sweep_kill");
  const std::string scenario = ShortScenarioFile(dir), out = dir + "/results";

  const pid_t first = StartEval(scenario, out);
  // Kill it once some, but not all, episodes have finished.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (Files(out, ".json").empty() && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  kill(first, SIGKILL);
  int status = 0;
  waitpid(first, &status, 0);
  const size_t after_kill = Files(out, ".json").size();
  ASSERT_GE(after_kill, 1u);
  ASSERT_LT(after_kill, 6u) << "the sweep finished before it could be killed";

  const pid_t second = StartEval(scenario, out);
  waitpid(second, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);

  const std::vector<fs::path> results = Files(out, ".json");
  EXPECT_EQ(results.size(), 6u);
  std::set<uint64_t> seeds;
  for (const fs::path& p : results) seeds.insert(metrics::LoadResult(p.string()).seed);
  EXPECT_EQ(seeds.size(), 6u);
  for (const auto& e : fs::recursive_directory_iterator(out))
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
}

// A result a killed worker left half-written (RESULT.tmp.PID, never renamed) is removed when the
// rerun runs its episode: the deterministic case of the kill above, whose timing is chance.
TEST(Sweep, AHalfWrittenResultOfAKilledRunIsRemovedWhenItsEpisodeRunsAgain) {
  const std::string dir = FreshDir("sweep_half_written");
  const std::string scenario = ShortScenarioFile(dir), out = dir + "/results";
  int status = 0;
  waitpid(StartEval(scenario, out), &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  std::vector<fs::path> results = Files(out, ".json");
  ASSERT_EQ(results.size(), 6u);
  // As if the worker of one episode was killed between writing and renaming.
  const fs::path lost = results.front();
  const fs::path half = lost.string() + ".tmp.999999";
  fs::rename(lost, half);
  waitpid(StartEval(scenario, out), &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_TRUE(fs::exists(lost));
  EXPECT_FALSE(fs::exists(half));
  EXPECT_EQ(Files(out, ".json").size(), 6u);
}

// A tts eval into a folder another eval is still writing is refused (harness/eval/output_lock.h)
// and writes nothing; once the other is done it runs every episode. The other eval is stood in
// for by this process holding its lock: a real first eval of the idle controller could finish
// before the second had started (the test failed so once under a loaded ctest -j2).
TEST(Sweep, ASecondEvalIntoTheSameFolderIsRefusedWhileTheFirstRuns) {
  const std::string dir = FreshDir("sweep_twice");
  const std::string scenario = ShortScenarioFile(dir), out = dir + "/results";
  {
    const eval::OutputLock first(out, "idle", 0, 1);
    const pid_t second = StartEval(scenario, out);
    int status = 0;
    waitpid(second, &status, 0);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 2) << "the second eval ran";
    EXPECT_EQ(Files(out, ".json").size(), 0u);
  }
  const pid_t again = StartEval(scenario, out);
  int status = 0;
  waitpid(again, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_EQ(Files(out, ".json").size(), 6u);
}

}  // namespace
}  // namespace tts
