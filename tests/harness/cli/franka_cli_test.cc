// The hardware path through the command line, end to end on 127.0.0.1: `tts franka-emulator`
// as its own process (the simulated Panda of the default scene), and `tts robot move
// --backend franka` through the safety layer and real libfranka to three poses, each reached
// within 1 mm (the command checks it and exits 1 otherwise); bad input exits 2.

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include <gtest/gtest.h>

#include "tests/support/cli_run.h"

extern char** environ;

namespace tts {
namespace {

// `tts franka-emulator` in the background for the lifetime of this object.
class Emulator {
 public:
  Emulator() {
    char* argv[] = {const_cast<char*>(TTS_BINARY), const_cast<char*>("franka-emulator"), const_cast<char*>("--seconds"),
                    const_cast<char*>("120"), nullptr};
    EXPECT_EQ(posix_spawn(&pid_, TTS_BINARY, nullptr, nullptr, argv, environ), 0);
    std::this_thread::sleep_for(std::chrono::seconds(3));  // the scene's world is built first
  }
  ~Emulator() {
    kill(pid_, SIGTERM);
    int status = 0;
    waitpid(pid_, &status, 0);
  }

 private:
  pid_t pid_ = 0;
};

TEST(FrankaCli, RobotMoveReachesThreePosesOnTheEmulatorAndRefusesBadInput) {
  Emulator emulator;
  const char* poses[] = {"0.45,0.1,0.3,0,1,0,0", "0.5,-0.15,0.15,0,1,0,0", "0.35,0.0,0.45,0,1,0,0"};
  for (const char* pose : poses) {
    testing::CliRun r =
        testing::Tts(std::string("robot move --backend franka --robot-ip 127.0.0.1 --no-realtime --to ") + pose);
    std::cout << pose << ": " << r.out;
    EXPECT_EQ(r.exit_code, 0) << r.out;
    EXPECT_NE(r.out.find("reached: error"), std::string::npos) << r.out;
  }
  EXPECT_EQ(testing::Tts("robot move --backend sim --robot-ip 127.0.0.1 --to 0.4,0,0.3,0,1,0,0").exit_code, 2);
  EXPECT_EQ(testing::Tts("robot move --backend franka --robot-ip 127.0.0.1 --to 0.4,0,0.3,1,1,0,0").exit_code, 2);
}

}  // namespace
}  // namespace tts
