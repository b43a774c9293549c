// The hardware path through the command line, end to end on 127.0.0.1 (issue 14's Done-when):
// `tts franka-emulator` as its own process (the simulated Panda and Franka Hand of the default
// scene), and through real libfranka against it:
// - `tts run --backend franka` of a controller plug-in (tcp_square: proprioception only) for
//   60 s with zero libfranka exceptions, its views from two "cameras" fed by a video file
//   (--cameras) and recorded (--video);
// - `tts robot move --backend franka` to three poses (over the red cube, at it, lifted), each
//   reached within 1 mm (the command checks it and exits 1 otherwise), with
//   `tts robot gripper` grasping the cube in between: it ends 20 cm up, held by friction;
// - tracking error and lost packets printed by the commands; privileged controllers and bad
//   input refused with exit 2.

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>
#include <opencv2/videoio.hpp>

#include "tests/support/cli_run.h"

extern char** environ;

namespace tts {
namespace {

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// `tts franka-emulator` in the background until Stop(); its output goes to a file.
class Emulator {
 public:
  Emulator() : log_(::testing::TempDir() + "franka_emulator_" + std::to_string(getpid()) + ".log") {
    char* argv[] = {const_cast<char*>(TTS_BINARY), const_cast<char*>("franka-emulator"), const_cast<char*>("--seconds"),
                    const_cast<char*>("600"), nullptr};
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
    EXPECT_EQ(posix_spawn(&pid_, TTS_BINARY, &actions, nullptr, argv, environ), 0);
    posix_spawn_file_actions_destroy(&actions);
    // The scene's world is built first; then it says where it listens (or exits: port in use).
    for (int k = 0; k < 600 && ReadFile(log_).find("research interface") == std::string::npos; ++k) {
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = 0;
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  }
  bool listening() const { return pid_ > 0; }
  ~Emulator() { Stop(); }
  // Ends the emulator; what it printed (its statistics and the objects' positions).
  std::string Stop() {
    if (pid_ > 0) {
      kill(pid_, SIGTERM);
      int status = 0;
      waitpid(pid_, &status, 0);
      pid_ = 0;
    }
    return ReadFile(log_);
  }

 private:
  std::string log_;
  pid_t pid_ = 0;
};

// The z of an object in the emulator's exit report ("name x y z"), or NaN.
double ObjectZ(const std::string& report, const std::string& name) {
  std::istringstream in(report);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream l(line);
    std::string n;
    double x, y, z;
    if (l >> n >> x >> y >> z && n == name) return z;
  }
  return std::nan("");
}

// A camera file whose two cameras play a small grey video.
std::string CameraFile() {
  const std::string video = ::testing::TempDir() + "franka_cli_cameras.avi";
  cv::VideoWriter writer(video, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 15, cv::Size(160, 120));
  for (int k = 0; k < 10; ++k) writer.write(cv::Mat(120, 160, CV_8UC3, cv::Scalar(20 * k, 128, 128)));
  writer.release();
  const std::string file = ::testing::TempDir() + "franka_cli_cameras.yaml";
  std::ofstream(file) << "cameras: {width: 64, height: 64}\nsources: {third_person: " << video
                      << ", eye_in_hand: " << video << "}\n";
  return file;
}

testing::CliRun Cli(const std::string& args) {
  testing::CliRun r = testing::Tts(args);
  std::cout << "$ tts " << args << "\n" << r.out;
  return r;
}

TEST(FrankaCli, ARunOfAControllerThreePosesAndAGraspOfACubeOnTheEmulator) {
  Emulator emulator;
  ASSERT_TRUE(emulator.listening()) << emulator.Stop();
  const std::string link = " --backend franka --robot-ip 127.0.0.1 --no-realtime";

  const std::string video = ::testing::TempDir() + "franka_cli_run.mp4";
  testing::CliRun run = Cli("run" + link + " --controller tcp_square --duration 60 --instruction 'trace a square'" +
                            " --cameras " + CameraFile() + " --video " + video);
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_NE(run.out.find("video: " + video), std::string::npos);
  EXPECT_NE(run.out.find("duration after"), std::string::npos);
  EXPECT_NE(run.out.find("libfranka exceptions: 0"), std::string::npos);

  // The default scene's red cube (4 cm) stands at (0.5, 0, 0.02); the robot base is the origin.
  EXPECT_EQ(Cli("robot gripper" + link + " --move 0.08").exit_code, 0);
  testing::CliRun move = Cli("robot move" + link + " --speed 0.15 --to 0.5,0,0.14,0,1,0,0 --to 0.5,0,0.02,0,1,0,0");
  EXPECT_EQ(move.exit_code, 0);
  testing::CliRun grasp = Cli("robot gripper" + link + " --grasp 0.04 --force 40 --epsilon 0.005");
  EXPECT_EQ(grasp.exit_code, 0);
  EXPECT_NE(grasp.out.find("grasped yes"), std::string::npos);
  testing::CliRun lift = Cli("robot move" + link + " --speed 0.1 --to 0.5,0,0.22,0,1,0,0");
  EXPECT_EQ(lift.exit_code, 0);
  for (const testing::CliRun* r : {&move, &lift}) {
    EXPECT_NE(r->out.find("reached: error"), std::string::npos);
    EXPECT_NE(r->out.find("lowest control_command_success_rate"), std::string::npos);
    EXPECT_NE(r->out.find("libfranka exceptions: 0"), std::string::npos);
  }
  EXPECT_NE(Cli("robot gripper" + link + " --read").out.find("grasped yes"), std::string::npos);

  // Refused: a privileged controller, bad input.
  EXPECT_EQ(Cli("run" + link + " --controller expert --duration 1").exit_code, 2);
  EXPECT_EQ(Cli("run" + link + " --controller tcp_square --duration 1 --video " + video).exit_code, 2);  // no cameras
  EXPECT_EQ(Cli("robot move --backend sim --robot-ip 127.0.0.1 --to 0.4,0,0.3,0,1,0,0").exit_code, 2);
  EXPECT_EQ(Cli("robot move" + link + " --to 0.4,0,0.3,1,1,0,0").exit_code, 2);

  const std::string report = emulator.Stop();
  std::cout << report;
  EXPECT_NE(report.find(" 0 reflexes"), std::string::npos);
  EXPECT_GT(ObjectZ(report, "red_cube"), 0.2) << "the cube is lifted with the hand";
}

}  // namespace
}  // namespace tts
