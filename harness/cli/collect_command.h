#pragma once
// tts collect: demonstrations into an HDF5 dataset (harness/collect/collection.h).

#include <CLI/CLI.hpp>

namespace tts::cli {

void AddCollectCommand(CLI::App& app);

}  // namespace tts::cli
