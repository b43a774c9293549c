#pragma once
// The hardware path's commands, built only with libfranka (issue 14):
//   tts franka-emulator --scene FILE [--host 127.0.0.1] [--seconds S]
//   tts robot move --backend franka --robot-ip IP --to x,y,z,qw,qx,qy,qz [--to ...] [--speed M/S]
//   tts robot gripper --backend franka --robot-ip IP (--move W | --grasp W [--force N] | --read)
//   tts run --backend franka (the runner behind eval_command.h's hook)

#include <CLI/CLI.hpp>

namespace tts::cli {

void AddFrankaEmulatorCommand(CLI::App& app);
// Adds `move` under the existing `robot` subcommand.
void AddRobotMoveCommand(CLI::App& robot);
void AddRobotGripperCommand(CLI::App& robot);
// Makes `tts run --backend franka` run on libfranka (SetHardwareRunner).
void RegisterFrankaRunner();

}  // namespace tts::cli
