#pragma once
#include <CLI/CLI.hpp>

namespace tts::cli {
// `tts dataset info|video|graph`: look at a recorded dataset (docs/dataset.md).
void AddDatasetCommand(CLI::App& app);
}  // namespace tts::cli
