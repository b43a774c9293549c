#pragma once
#include <CLI/CLI.hpp>

namespace tts::cli {
// `tts eval`, `tts report`, `tts run`: evaluate controllers and tabulate the results.
void AddEvalCommands(CLI::App& app);
}  // namespace tts::cli
