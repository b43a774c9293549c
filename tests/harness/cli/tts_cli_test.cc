// The tts program as a user runs it: output, files and exit codes.

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/support/cli_run.h"

#include "common/config/data_path.h"

namespace tts {
namespace {

// An output path no earlier command wrote: these commands are refused before they write, and a
// file some other program left at a fixed path (say /tmp/x) must not change what they say.
std::string Unwritten() {
  return (std::filesystem::temp_directory_path() / ("tts_cli_unwritten_" + std::to_string(::getpid()))).string();
}

using tts::testing::CliRun;
using tts::testing::Tts;

// The numbers of a JSON array field, e.g. "position":[x,y,z].
std::vector<double> Field(const std::string& json, const std::string& key) {
  const size_t start = json.find("\"" + key + "\":[");
  if (start == std::string::npos) return {};
  std::vector<double> values;
  const char* p = json.c_str() + start + key.size() + 4;
  while (*p && *p != ']') {
    char* end = nullptr;
    values.push_back(std::strtod(p, &end));
    p = *end == ',' ? end + 1 : end;
  }
  return values;
}

TEST(TtsCli, FkPrintsTheReadyPoseTcp) {
  const CliRun r = Tts("robot fk --joints 0,-0.7853981634,0,-2.3561944902,0,1.5707963268,0.7853981634");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  // The Panda's ready-pose TCP: 0.307 m ahead of the base, 0.487 m up, pointing down.
  const std::vector<double> p = Field(r.out, "position"), quat = Field(r.out, "quaternion"), q = Field(r.out, "joints");
  ASSERT_EQ(p.size(), 3u) << r.out;
  EXPECT_NEAR(p[0], 0.3069, 1e-3);
  EXPECT_NEAR(p[1], 0.0, 1e-6);
  EXPECT_NEAR(p[2], 0.4869, 1e-3);
  ASSERT_EQ(quat.size(), 4u) << r.out;
  EXPECT_NEAR(std::abs(quat[1]), 1.0, 1e-6) << "pointing down: a half turn about x";
  ASSERT_EQ(q.size(), 7u) << r.out;
  EXPECT_NEAR(q[3], -2.3561944902, 1e-9);
}

TEST(TtsCli, IkSolvesAReachablePoseAndFailsOnAnUnreachableOne) {
  const CliRun ok = Tts("robot ik --pose 0.5,0.1,0.25,0,1,0,0");
  ASSERT_EQ(ok.exit_code, 0) << ok.out;
  const std::vector<double> p = Field(ok.out, "position");
  ASSERT_EQ(p.size(), 3u) << ok.out;
  EXPECT_NEAR(p[0], 0.5, 1e-4);
  EXPECT_NEAR(p[1], 0.1, 1e-4);
  EXPECT_NEAR(p[2], 0.25, 1e-4);
  EXPECT_EQ(Field(ok.out, "joints").size(), 7u);
  const CliRun far = Tts("robot ik --pose 2,0,0.3,0,1,0,0");
  EXPECT_EQ(far.exit_code, 1) << far.out;
  EXPECT_NE(far.out.find("no solution"), std::string::npos) << far.out;
}

TEST(TtsCli, BadInputIsOneLineAndExitCode2) {
  for (const std::string& args :
       {std::string("robot fk --joints 1,2,x,4,5,6,7"), std::string("robot fk --joints 1,2"),
        std::string("robot fk --joints 0,0,0,0,0,0,0 --bogus"), std::string("robot ik --pose 0.5,0,0.3,2,0,0,0"),
        std::string("render --scene /nonexistent.yaml --out ") + Unwritten(), std::string("nosuchcommand"),
        std::string("run --scenario nosuch --controller idle"),
        std::string("run --scenario ss_seen --controller nosuch"),
        std::string("eval --scenario ss_seen --controller idle --config /etc/hostname --out ") + Unwritten(),
        std::string("eval --scenario ss_seen --controller idle --episodes 0 --out ") + Unwritten(),
        std::string("report /nonexistent_dir"),
        std::string("tracks eval --checkpoint /etc/hostname --data /etc/hostname --out ") + Unwritten(),
        std::string("tracks show --checkpoint /etc/hostname --data /etc/hostname --demo 0 --out ") + Unwritten() + ".mp4",
        std::string("train track --config /nonexistent.yaml --out ") + Unwritten()}) {
    const CliRun r = Tts(args);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << args << ": " << r.out;
  }
}

TEST(TtsCli, RelationEvalNeedsTheVerifierForItsModes) {
  const std::string ltp = config::ResolveDataPath("controllers/checkpoints/ltp.pt");
  for (const char* mode : {"cascade", "only_verifier"}) {
    const CliRun r = Tts("relation eval --checkpoint " + ltp + " --data " + ltp + " --mode " + mode + " --out " + Unwritten());
    EXPECT_EQ(r.exit_code, 2) << r.out;
    EXPECT_NE(r.out.find("--verifier: needed for modes only_verifier and cascade"), std::string::npos) << r.out;
  }
  const CliRun bad = Tts("relation eval --checkpoint " + ltp + " --data " + ltp + " --mode both --out " + Unwritten());
  EXPECT_EQ(bad.exit_code, 2) << bad.out;
  const CliRun train = Tts("train verifier --config /nonexistent.yaml --out " + Unwritten());
  EXPECT_EQ(train.exit_code, 2) << train.out;
  EXPECT_NE(train.out.find("/nonexistent.yaml"), std::string::npos) << train.out;
}

TEST(TtsCli, ReportWritesTable2NextToTable1WhenRelationResultsAreThere) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("tts_cli_table2_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  {
    std::FILE* f = std::fopen((dir / "table2.json").c_str(), "w");
    std::fputs(
        "{\"header\": [\"# Table II test\"], \"rows\": [{\"mode\": \"cascade\", \"family\": \"all\", "
        "\"rollouts\": 2, \"pair_checks\": 100, \"pair_correct\": 99, \"unperceived_checks\": 0, "
        "\"true_changes\": 10, \"detected\": 9, \"flags\": 9, \"matched_flags\": 9, \"delays_s\": [0.2], "
        "\"missed\": [], \"verifier_calls\": 8, \"compute_ms_per_check\": 1.5, \"checks_per_rollout\": 50, "
        "\"modelled_s_per_rollout\": 0.8, \"confusions\": {}}]}",
        f);
    std::fclose(f);
  }
  const CliRun r = Tts("report " + dir.string());
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_TRUE(fs::exists(dir / "table1.md"));
  ASSERT_TRUE(fs::exists(dir / "table2.md")) << r.out;
  EXPECT_TRUE(fs::exists(dir / "table2.csv"));
  EXPECT_NE(r.out.find("| cascade | all | 2 | 99.0% (99/100)"), std::string::npos) << r.out;
  // A broken table2.json is a clear error naming the file.
  {
    std::FILE* f = std::fopen((dir / "table2.json").c_str(), "w");
    std::fputs("{\"rows\": 3}", f);
    std::fclose(f);
  }
  const CliRun bad = Tts("report " + dir.string());
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.out.find("table2.json"), std::string::npos) << bad.out;
  fs::remove_all(dir);
}

TEST(TtsCli, UnknownControllerSettingIsRefusedNamingTheKey) {
  for (const std::string& args : {std::string("run --scenario ss_seen --controller expert --set hover_mm=0.1"),
                                  std::string("eval --scenario ss_seen --controller expert --set planner.hover_mm=1 "
                                              "--out ") + Unwritten()}) {
    const CliRun r = Tts(args);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.out;
    EXPECT_NE(r.out.find("unknown key '"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("hover_mm'"), std::string::npos) << r.out;
  }
}

TEST(TtsCli, EverySubcommandHasHelp) {
  for (const char* sub : {"render", "robot", "robot fk", "robot ik", "demo", "eval", "report", "run", "collect",
                          "train", "tracks eval", "tracks show"}) {
    const CliRun r = Tts(std::string(sub) + " --help");
    EXPECT_EQ(r.exit_code, 0) << sub;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << sub << ": " << r.out;
  }
}

TEST(TtsCli, RenderWritesBothViews) {
  const std::string out = ::testing::TempDir() + "/tts_render";
  const CliRun r = Tts("render --scene " + config::ResolveDataPath("scenarios/scenes/default.yaml") + " --out " + out +
                       " --width 64 --height 48");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  for (const char* view : {"third_person", "eye_in_hand"})
    for (const char* kind : {"_rgb.png", "_depth.png", "_depth_mm.png", "_seg.png"})
      EXPECT_TRUE(std::filesystem::exists(out + "/" + view + kind)) << view << kind;
  EXPECT_TRUE(std::filesystem::exists(out + "/entities.json"));
}

TEST(TtsCli, RenderShowsAScenariosEpisodeAndMeasuresItsFraming) {
  const std::string out = ::testing::TempDir() + "/tts_render_scenario";
  CliRun r = Tts("render --scenario ss_seen --seed 3001 --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("ss_seen seed 3001 at 128x128"), std::string::npos) << r.out;
  EXPECT_TRUE(std::filesystem::exists(out + "/third_person_seg.png"));
  r = Tts("render --scenario dpp_seen --measure 1");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("| third_person | blue_box | 1 | 1 | 0 |"), std::string::npos) << r.out;
  r = Tts("render --scenario dpp_seen --scene " + config::ResolveDataPath("scenarios/scenes/default.yaml"));
  EXPECT_EQ(r.exit_code, 2) << r.out;
  r = Tts("render --scenario dpp_seen");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("--out is required"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace tts
