// Training resumes after kill -9 with nothing lost or repeated: a forked child trains, the
// test kills it with SIGKILL once it has checkpointed, resumes in the same directory, and
// compares everything with an uninterrupted run of the same config.

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>

#include "controllers/tts/learning/train_loop_torch.h"
#include "controllers/tts/relation/ltp_model.h"
#include "tests/controllers/tts/relation/synthetic_ltp.h"

namespace tts::relation {
namespace {

namespace fs = std::filesystem;

// curves.csv without the samples/s column (timing differs between runs).
std::vector<std::string> CurveRows(const fs::path& dir) {
  std::ifstream in(dir / "curves.csv");
  std::vector<std::string> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    size_t a = 0, b;
    while ((b = line.find(',', a)) != std::string::npos) {
      f.push_back(line.substr(a, b - a));
      a = b + 1;
    }
    f.push_back(line.substr(a));
    if (f.size() > 3) f[3] = "";
    std::string s;
    for (const auto& x : f) s += x + ",";
    rows.push_back(s);
  }
  return rows;
}

TEST(TrainResume, AfterKillNineNothingIsLostOrRepeated) {
  // 32 px crops make a step take a few ms, so the kill lands mid-run.
  const auto train = testing::SyntheticExamples(160, 32, 2), val = testing::SyntheticExamples(20, 32, 3);
  const LtpConfig cfg = testing::TinyConfig(32, 8);  // 20 steps per epoch, 160 steps
  const fs::path base = fs::temp_directory_path() / ("tts_train_resume_test_" + std::to_string(::getpid()));
  fs::remove_all(base);
  const fs::path killed = base / "killed", straight = base / "straight";
  fs::create_directories(killed);

  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    TrainLtp(cfg, train, val, "test", killed.string());
    _exit(0);
  }
  // Kill it as soon as a checkpoint past step 8 exists.
  const fs::path ckpt = killed / "checkpoint.pt";
  int64_t step_at_kill = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < deadline) {
    if (fs::exists(ckpt)) {
      try {
        step_at_kill = learning::ReadCheckpointMeta(ckpt.string()).step;
      } catch (...) {
      }
      if (step_at_kill >= 8) break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the training child ended before it was killed";
  ASSERT_FALSE(fs::exists(killed / "ltp.pt")) << "the child finished before the kill";
  ASSERT_GE(step_at_kill, 8);

  const auto resumed = TrainLtp(cfg, train, val, "test", killed.string());
  EXPECT_TRUE(resumed.resumed);
  EXPECT_EQ(resumed.steps, 160);
  const auto whole = TrainLtp(cfg, train, val, "test", straight.string());
  EXPECT_FALSE(whole.resumed);

  // Same weights, same curves (every step once: no row lost or repeated).
  auto a = LtpPredictor::Load((killed / "ltp.pt").string());
  auto b = LtpPredictor::Load((straight / "ltp.pt").string());
  EXPECT_EQ(a->Logits(val[0].input), b->Logits(val[0].input));
  EXPECT_EQ(a->meta().step, b->meta().step);
  const auto rows_a = CurveRows(killed), rows_b = CurveRows(straight);
  EXPECT_EQ(rows_a, rows_b);
  EXPECT_EQ(rows_b.size(), 1u + 160 / 2);  // header + a row every log_every = 2 steps
  EXPECT_EQ(resumed.val_accuracy, whole.val_accuracy);
  fs::remove_all(base);
}

}  // namespace
}  // namespace tts::relation
