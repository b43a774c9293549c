#pragma once
// Runs the built tts binary (TTS_BINARY, set by the test's CMake target) as a user would and
// captures what it printed: for tests of the command line.

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace tts::testing {

struct CliRun {
  int exit_code;
  std::string out;  // stdout and stderr
};

inline CliRun Tts(const std::string& args) {
  const std::string cmd = std::string(TTS_BINARY) + " " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buffer;
  while (fgets(buffer.data(), buffer.size(), pipe)) out += buffer.data();
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

}  // namespace tts::testing
