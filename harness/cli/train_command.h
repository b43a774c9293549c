#pragma once
#include <CLI/CLI.hpp>

namespace tts::cli {
// `tts train <model> --config FILE --out DIR`: train a learned model (docs/learning.md).
void AddTrainCommand(CLI::App& app);
// `tts relation eval --checkpoint FILE --data FILE...`: Table II's only_ltp row on held-out demos.
void AddRelationCommand(CLI::App& app);
// `tts graph build --checkpoint FILE --data FILE... --out DIR`: temporal graphs from perceived changes.
void AddGraphCommand(CLI::App& app);
}  // namespace tts::cli
