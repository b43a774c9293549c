// The same small sweep through a one-node Slurm cluster started here (tests/support/
// slurm_cluster.sh: munged, slurmctld, slurmd under a temp folder) and on local workers:
// merged tables identical; an array cancelled midway leaves a report that shows the missing
// shards, and submitting again resumes it to the same tables.

#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/config/data_path.h"
#include "tests/support/cli_run.h"

namespace tts {
namespace {

namespace fs = std::filesystem;
using testing::CliRun;
using testing::Tts;

std::string Shell(const std::string& command, int* code = nullptr) {
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  std::string out;
  char buffer[4096];
  while (fgets(buffer, sizeof buffer, pipe)) out += buffer;
  const int status = pclose(pipe);
  if (code) *code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return out;
}

std::string ShortScenario(const std::string& dir, const std::string& setting, double seconds) {
  std::ifstream in(config::ResolveDataPath("scenarios/settings/" + setting + ".yaml"));
  std::stringstream out;
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("time_limit_s:", 0) != 0) out << line << "\n";
  out << "time_limit_s: " << seconds << "\n";
  const std::string path = dir + "/" + setting + "_short.yaml";
  std::ofstream(path) << out.str();
  return path;
}

// The cells of a merged sweep without what differs between runs (speed).
nlohmann::json Cells(const std::string& out) {
  std::ifstream f(out + "/merged.json");
  nlohmann::json cells = nlohmann::json::parse(f)["cells"];
  for (auto& c : cells) c.erase("speed");
  return cells;
}

class SlurmSweep : public ::testing::Test {
 protected:
  void SetUp() override {
    // The daemons are in /usr/sbin, which a test's PATH may lack.
    setenv("PATH",
           ("/usr/sbin:/sbin:" + std::string(std::getenv("PATH") ? std::getenv("PATH") : "/usr/bin:/bin")).c_str(), 1);
    if (Shell("for b in sbatch slurmctld slurmd munged; do command -v $b >/dev/null || echo missing; done")
            .find("missing") != std::string::npos)
      GTEST_SKIP() << "slurm-wlm and munge are not installed (scripts/install_deps.sh installs them)";
    dir_ = ::testing::TempDir() + "/slurm_sweep";
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    int code = 0;
    const std::string conf = Shell(
        "bash " + config::ResolveDataPath("tests/support/slurm_cluster.sh") + " start " + dir_ + "/cluster", &code);
    ASSERT_EQ(code, 0) << conf;
    started_ = true;
    setenv("SLURM_CONF", (dir_ + "/cluster/slurm.conf").c_str(), 1);
  }
  void TearDown() override {
    if (started_)
      Shell("scancel --user=root; bash " + config::ResolveDataPath("tests/support/slurm_cluster.sh") + " stop " + dir_ +
            "/cluster");
  }
  std::string dir_;
  bool started_ = false;
};

TEST_F(SlurmSweep, SameTablesAsLocalAndACancelledArrayResumes) {
  const std::string ss = ShortScenario(dir_, "ss_seen", 2.0), dpp = ShortScenario(dir_, "dpp_seen", 2.0);
  const std::string file = dir_ + "/small.yaml";
  std::ofstream(file) << "name: small\ncontrollers:\n  - {controller: idle}\n  - {controller: expert}\nsettings: ["
                      << ss << ", " << dpp << "]\nepisodes: 2\nshards: 4\nslurm: {time_limit: '00:10:00'}\n";

  const CliRun local = Tts("sweep run " + file + " --out " + dir_ + "/local --jobs 2");
  ASSERT_EQ(local.exit_code, 0) << local.out;

  const CliRun slurm = Tts("sweep run " + file + " --out " + dir_ + "/slurm --slurm --wait");
  ASSERT_EQ(slurm.exit_code, 0) << slurm.out << Shell("cat " + dir_ + "/slurm/slurm/*.log");
  EXPECT_NE(slurm.out.find("8 episodes, 0 missing"), std::string::npos) << slurm.out;
  EXPECT_EQ(Cells(dir_ + "/slurm"), Cells(dir_ + "/local"));

  // Cancel an array once its first result is in: the merge still runs and shows what is
  // missing; submitting again runs only the unfinished shards.
  const std::string out = dir_ + "/killed";
  const CliRun submitted = Tts("sweep run " + file + " --out " + out + " --slurm");
  ASSERT_EQ(submitted.exit_code, 0) << submitted.out;
  const std::string array = submitted.out.substr(10, submitted.out.find(' ', 10) - 10);  // "array job N ..."
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(300);
  auto results = [&] {
    int n = 0;
    if (fs::exists(out + "/shards"))
      for (const auto& e : fs::recursive_directory_iterator(out + "/shards"))
        n += e.path().filename().string().rfind("ep", 0) == 0 && e.path().extension() == ".json";
    return n;
  };
  while (results() == 0 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  Shell("scancel " + array);
  while (!fs::exists(out + "/merged.json") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  ASSERT_TRUE(fs::exists(out + "/merged.json")) << "the merge job did not run after the cancel";
  std::ifstream f(out + "/merged.json");
  const nlohmann::json partial = nlohmann::json::parse(f);
  ASSERT_FALSE(partial["complete"].get<bool>()) << "the array finished before it was cancelled";
  std::ifstream md(out + "/sweep.md");
  std::stringstream report;
  report << md.rdbuf();
  EXPECT_NE(report.str().find("INCOMPLETE"), std::string::npos) << report.str();

  const CliRun resumed = Tts("sweep run " + file + " --out " + out + " --slurm --wait");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.out;
  EXPECT_NE(resumed.out.find("8 episodes, 0 missing"), std::string::npos) << resumed.out;
  EXPECT_EQ(Cells(out), Cells(dir_ + "/local"));
}

}  // namespace
}  // namespace tts
