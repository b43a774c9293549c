#pragma once
// The hardware path's commands, built only with libfranka (issue 14):
//   tts franka-emulator --scene FILE [--host 127.0.0.1] [--seconds S]
//   tts robot move --backend franka --robot-ip IP --to x,y,z,qw,qx,qy,qz [--speed M/S]

#include <CLI/CLI.hpp>

namespace tts::cli {

void AddFrankaEmulatorCommand(CLI::App& app);
// Adds `move` under the existing `robot` subcommand.
void AddRobotMoveCommand(CLI::App& robot);

}  // namespace tts::cli
