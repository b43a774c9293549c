#pragma once

#include <CLI/CLI.hpp>

namespace tts::cli {

// `tts sweep plan|run|shard|merge|compare`: sweep files (docs/sweeps.md).
void AddSweepCommand(CLI::App& app);

}  // namespace tts::cli
