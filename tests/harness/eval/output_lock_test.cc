// One sweep at a time per results folder, controller and shard (harness/eval/output_lock.h).

#include "harness/eval/output_lock.h"

#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace tts::eval {
namespace {

namespace fs = std::filesystem;

TEST(OutputLock, ASecondHolderIsRefusedUntilTheFirstLetsGo) {
  const std::string dir = ::testing::TempDir() + "/output_lock_" + std::to_string(::getpid());
  fs::remove_all(dir);
  {
    const OutputLock first(dir, "tts", 0, 1);
    try {
      OutputLock second(dir, "tts", 0, 1);
      ADD_FAILURE() << "a second lock of the same folder, controller and shard was granted";
    } catch (const OutputBusyError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(dir), std::string::npos) << what;
      EXPECT_NE(what.find("pid " + std::to_string(::getpid())), std::string::npos) << what;
    }
    // Another controller or another shard of the sweep is another lock.
    EXPECT_NO_THROW(OutputLock(dir, "expert", 0, 1));
    EXPECT_NO_THROW(OutputLock(dir, "tts", 1, 2));
  }
  EXPECT_NO_THROW(OutputLock(dir, "tts", 0, 1));  // released with the first
  fs::remove_all(dir);
}

TEST(OutputLock, AKilledHolderLeavesNoStaleLock) {
  const std::string dir = ::testing::TempDir() + "/output_lock_kill_" + std::to_string(::getpid());
  fs::remove_all(dir);
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  if (child == 0) {
    const OutputLock held(dir, "tts", 0, 1);
    const char c = 1;
    if (::write(ready[1], &c, 1) != 1) _exit(2);
    ::pause();
    _exit(0);
  }
  char c = 0;
  ASSERT_EQ(::read(ready[0], &c, 1), 1);
  EXPECT_THROW(OutputLock(dir, "tts", 0, 1), OutputBusyError);  // held by the child
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  EXPECT_NO_THROW(OutputLock(dir, "tts", 0, 1));
  ::close(ready[0]);
  ::close(ready[1]);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tts::eval
