#pragma once
#include <CLI/CLI.hpp>

namespace tts::cli {
// `tts demo --out DIR`: render the default scene, pick up a cube, render again.
void AddDemoCommand(CLI::App& app);
}  // namespace tts::cli
