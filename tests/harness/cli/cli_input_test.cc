// The command line against the inputs that used to slip through (issue 10): numbers that must
// fit, outputs that must not overwrite inputs, tts eval's exit status, and result folders
// that must not mix configs. Run through the built binary, as a user would.

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/cli_run.h"

#include "common/config/data_path.h"

namespace tts {
namespace {

namespace fs = std::filesystem;
using tts::testing::CliRun;
using tts::testing::Tts;

std::string TempDir(const std::string& name) {
  const std::string dir = ::testing::TempDir() + "/cli_input_test_" + std::to_string(::getpid()) + "_" + name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string Read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// A copy of ss_seen at `path` with `time_limit_s: limit` (idle episodes are then quick) and
// the first `replace_from` of a line replaced by `replace_to`.
std::string ScenarioCopy(const std::string& path, const std::string& limit, const std::string& replace_from = "",
                         const std::string& replace_to = "") {
  std::ifstream in(config::ResolveDataPath("scenarios/settings/ss_seen.yaml"));
  std::stringstream out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("time_limit_s:", 0) == 0) continue;
    if (!replace_from.empty() && line.find(replace_from) != std::string::npos)
      line.replace(line.find(replace_from), replace_from.size(), replace_to);
    out << line << "\n";
  }
  out << "time_limit_s: " << limit << "\n";
  std::ofstream(path) << out.str();
  return path;
}

void ExpectRefused(const std::string& args, const std::string& says) {
  const CliRun r = Tts(args);
  EXPECT_EQ(r.exit_code, 2) << args << ": " << r.out;
  EXPECT_NE(r.out.find(says), std::string::npos) << args << ": " << r.out;
}

TEST(CliInput, NumbersMustFit) {
  const std::string dir = TempDir("numbers");
  ExpectRefused("run --scenario ss_seen --controller idle --seed -1", "expected a seed");
  ExpectRefused("run --scenario ss_seen --controller idle --seed 18446744073709551616", "expected a seed");
  ExpectRefused("run --scenario ss_seen --controller idle --seed 12345678901234567890123", "expected a seed");
  ExpectRefused("render --scenario ss_seen --seed 1x --out " + dir, "expected a seed");
  ExpectRefused("render --scenario ss_seen --settle nan --out " + dir, "expected a finite number");
  ExpectRefused("render --scenario ss_seen --settle inf --out " + dir, "expected a finite number");
  ExpectRefused("collect --scenario ss_seen --episodes 0 --out " + dir + "/x.h5", "--episodes");
  EXPECT_FALSE(fs::exists(dir + "/x.h5"));
  // The largest seed is a seed.
  const CliRun ok = Tts("render --scenario ss_seen --seed 18446744073709551615 --out " + dir);
  EXPECT_EQ(ok.exit_code, 0) << ok.out;
}

TEST(CliInput, UnknownCommandsAndMissingValuesAreNamed) {
  ExpectRefused("bogus", "unknown command 'bogus'; the commands are render");
  ExpectRefused("eval --scenario --controller idle --out /tmp/x",
                "--scenario: expected a value, got the flag '--controller'");
}

TEST(CliInput, OutputsNeverOverwriteInputs) {
  const std::string dir = TempDir("outputs");
  const std::string scenario = ScenarioCopy(dir + "/short.yaml", "1.0");
  const std::string text = Read(scenario);
  ExpectRefused("run --scenario " + scenario + " --controller idle --trace " + scenario,
                "also the input of --scenario");
  ExpectRefused("run --scenario " + scenario + " --controller idle --video " + dir + "/../" +
                    fs::path(dir).filename().string() + "/short.yaml",
                "also the input of --scenario");
  EXPECT_EQ(Read(scenario), text);
  const std::string data = dir + "/d.h5";
  std::ofstream(data) << "stand-in dataset\n";
  ExpectRefused("dataset graph " + data + " --out " + data, "also the input of the dataset argument");
  EXPECT_EQ(Read(data), "stand-in dataset\n");
  ExpectRefused("eval --scenario ss_seen --controller idle --out ''", "expected a path to write to");
  ExpectRefused("eval --scenario ss_seen --controller idle --out " + data, "expected a directory");
  ExpectRefused("run --scenario ss_seen --controller idle --trace " + dir, "expected a file");
}

TEST(CliInput, RelativeScenarioPathsAreTheFileInTheWorkingDirectory) {
  const std::string dir = TempDir("relative");
  ScenarioCopy(dir + "/mine.yaml", "0.5");
  const std::string cmd = "cd " + dir + " && " + TTS_BINARY + " run --scenario ./mine.yaml --controller idle 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  char buffer[4096];
  while (fgets(buffer, sizeof buffer, pipe)) out += buffer;
  EXPECT_EQ(pclose(pipe), 0) << out;
  EXPECT_NE(out.find("after 0.5 s simulated"), std::string::npos) << out;
}

TEST(CliInput, EvalExitsNonZeroWhenEpisodesEndInAnError) {
  const std::string dir = TempDir("errors");
  // Three blocks cannot be placed apart in a 1 cm square: every episode fails to build.
  const std::string scenario = ScenarioCopy(dir + "/cramped.yaml", "1.0", "size: [0.30, 0.50]", "size: [0.01, 0.01]");
  const CliRun r = Tts("eval --scenario " + scenario + " --controller idle --episodes 2 --out " + dir + "/results");
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("2 errors"), std::string::npos) << r.out;
  // One line per reason, naming what went wrong (not only that a worker exited).
  EXPECT_NE(r.out.find("1 x error: " + scenario + ": cannot draw an episode for seed 3001: the objects do not fit"),
            std::string::npos)
      << r.out;
  // The results are written, marked as errors, so the table shows them.
  int results = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir + "/results")) {
    const std::string name = e.path().filename().string();
    if (name.size() > 5 && name.substr(name.size() - 5) == ".json" && name.find(".trace") == std::string::npos) {
      ++results;
      EXPECT_NE(Read(e.path().string()).find("\"outcome\": \"error\""), std::string::npos) << e.path();
    }
  }
  EXPECT_EQ(results, 2);
}

TEST(CliInput, ResultsOfAnotherConfigAreNeitherResumedNorPooled) {
  const std::string dir = TempDir("configs");
  const std::string scenario = ScenarioCopy(dir + "/short.yaml", "1.0");
  const std::string a = dir + "/a", b = dir + "/b";
  const std::string eval = "eval --scenario " + scenario + " --controller idle --no-traces ";
  ASSERT_EQ(Tts(eval + "--episodes 1 --out " + a).exit_code, 0);

  // A truncated result is run again, not counted as done.
  fs::path first;
  for (const auto& e : fs::recursive_directory_iterator(a))
    if (e.path().extension() == ".json") first = e.path();
  ASSERT_FALSE(first.empty());
  const std::string good = Read(first.string());
  std::ofstream(first) << good.substr(0, good.size() / 2);
  const CliRun redo = Tts(eval + "--episodes 1 --out " + a);
  EXPECT_EQ(redo.exit_code, 0) << redo.out;
  EXPECT_NE(redo.out.find("not a readable result"), std::string::npos) << redo.out;
  EXPECT_NE(redo.out.find("1 run now"), std::string::npos) << redo.out;
  // A whole record again (its wall time may differ by a digit), of the same config.
  const std::string again = Read(first.string());
  const auto hash = [](const std::string& record) { return record.substr(record.find("\"config_hash\""), 40); };
  EXPECT_EQ(again.substr(again.size() - 2), "}\n");
  EXPECT_EQ(hash(again), hash(good));

  // The scenario is edited: resuming into the same folder is refused, nothing is run.
  ScenarioCopy(scenario, "1.5");
  ExpectRefused(eval + "--episodes 2 --out " + a, "result(s) of another config");
  // Into a new folder it runs; a folder holding both configs in one cell is not pooled...
  ASSERT_EQ(Tts(eval + "--episodes 2 --out " + b).exit_code, 0);
  for (const auto& e : fs::recursive_directory_iterator(b))
    if (e.path().filename().string().rfind("ep001", 0) == 0)
      fs::copy_file(e.path(), first.parent_path() / e.path().filename());
  ExpectRefused("report " + a, "pool episodes of different configs");
  // ...unless asked to, with a warning.
  const CliRun mixed = Tts("report " + a + " --allow-mixed-configs");
  EXPECT_EQ(mixed.exit_code, 0) << mixed.out;
  EXPECT_NE(mixed.out.find("warning: mixed configs: idle on short: 1 episodes of config"), std::string::npos)
      << mixed.out;
}

}  // namespace
}  // namespace tts
