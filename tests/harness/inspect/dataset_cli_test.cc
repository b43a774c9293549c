// `tts dataset info|video|graph` as a user runs them: output, files and exit codes, and one
// clear line with exit code 2 on bad files and demos.

#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/cli_run.h"

#include "tests/harness/inspect/synthetic_dataset.h"

namespace tts::inspect {
namespace {

namespace fs = std::filesystem;

using tts::testing::CliRun;
using tts::testing::Tts;

const std::string& File() {
  static const std::string p = testing::WriteSyntheticDataset("cli.h5").string();
  return p;
}

TEST(TtsDataset, InfoPrintsTextAndJson) {
  const CliRun text = Tts("dataset info " + File());
  ASSERT_EQ(text.exit_code, 0) << text.out;
  EXPECT_NE(text.out.find("4 (robot 3, human 1; annotated 1)"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("(gripper, not_grasped -> grasped, red_block)"), std::string::npos) << text.out;
  const CliRun json = Tts("dataset info --json --verify " + File());
  ASSERT_EQ(json.exit_code, 0) << json.out;
  EXPECT_EQ(json.out.front(), '{') << json.out;
  EXPECT_NE(json.out.find("\"frames_verified\": 46"), std::string::npos) << json.out;
}

TEST(TtsDataset, VideoAndGraphWriteTheirFiles) {
  const std::string video = testing::TempPath("cli.mp4").string(), dot = testing::TempPath("cli.dot").string();
  const CliRun v = Tts("dataset video " + File() + " --demo 1 --out " + video + " --scale 2");
  ASSERT_EQ(v.exit_code, 0) << v.out;
  EXPECT_NE(v.out.find("demo_1, 13 frames at 7.50 fps"), std::string::npos) << v.out;
  EXPECT_GT(fs::file_size(video), 0u);
  const CliRun g = Tts("dataset graph " + File() + " --out " + dot + " --with-gripper");
  ASSERT_EQ(g.exit_code, 0) << g.out;
  EXPECT_NE(g.out.find("6 triplets, 8 edges, 2 start nodes, 2 branch nodes"), std::string::npos) << g.out;
  // By default the gripper's own transitions are left out (transition_graph.h, GraphFilter).
  const CliRun objects_only = Tts("dataset graph " + File() + " --out " + dot);
  ASSERT_EQ(objects_only.exit_code, 0) << objects_only.out;
  EXPECT_EQ(objects_only.out.find("6 triplets"), std::string::npos) << objects_only.out;
  std::stringstream text;
  text << std::ifstream(dot).rdbuf();
  EXPECT_NE(text.str().find("digraph transitions"), std::string::npos);
}

TEST(TtsDataset, BadInputIsOneLineAndExitCode2) {
  const std::string missing = testing::TempPath("missing.h5").string();
  const std::string not_hdf5 = testing::NotHdf5("not_hdf5.h5").string();
  const std::string cut = testing::TruncatedCopy(File(), "cut.h5").string();
  const std::string out = testing::TempPath("out").string();
  for (const std::string& file : {missing, not_hdf5, cut}) {
    for (const std::string& args : {"dataset info " + file, "dataset info --json " + file,
                                    "dataset video " + file + " --demo 0 --out " + out + ".mp4",
                                    "dataset graph " + file + " --out " + out + ".dot"}) {
      const CliRun r = Tts(args);
      EXPECT_EQ(r.exit_code, 2) << args << ": " << r.out;
      EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << args << ": " << r.out;
      EXPECT_NE(r.out.find(file), std::string::npos) << args << ": " << r.out;
    }
  }
  const CliRun bad_demo = Tts("dataset video " + File() + " --demo 9 --out " + out + ".mp4");
  EXPECT_EQ(bad_demo.exit_code, 2) << bad_demo.out;
  EXPECT_NE(bad_demo.out.find("demo_0 .. demo_3"), std::string::npos) << bad_demo.out;
  EXPECT_EQ(std::count(bad_demo.out.begin(), bad_demo.out.end(), '\n'), 1) << bad_demo.out;
  for (const std::string& args : {std::string("dataset"), "dataset video " + File() + " --out x.mp4",
                                  "dataset video " + File() + " --demo 0 --out /nonexistent/dir/x.mp4",
                                  "dataset video " + File() + " --demo 0 --out x.mp4 --scale 0"}) {
    const CliRun r = Tts(args);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.out;
  }
}

TEST(TtsDataset, EverySubcommandHasHelp) {
  for (const std::string sub : {"dataset", "dataset info", "dataset video", "dataset graph"}) {
    const CliRun r = Tts(sub + " --help");
    EXPECT_EQ(r.exit_code, 0) << sub;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << sub << ": " << r.out;
  }
}

}  // namespace
}  // namespace tts::inspect
