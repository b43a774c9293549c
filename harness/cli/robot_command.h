#pragma once
#include <CLI/CLI.hpp>

namespace tts::cli {
// `tts robot fk` and `tts robot ik`: the Panda's TCP kinematics in the robot base frame.
void AddRobotCommand(CLI::App& app);
}  // namespace tts::cli
