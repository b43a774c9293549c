#pragma once
#include <cstdint>
#include <string>

#include <CLI/CLI.hpp>

namespace tts::cli {
// `tts train track --config FILE --out DIR`: the Track Predictor (docs/track_predictor.md).
void RunTrainTrack(const std::string& config_path, const std::string& out, const std::string& data_dir,
                   int64_t stop_after, int max_demos);
// `tts tracks eval --checkpoint FILE --data FILE... --out DIR`: ADE/FDE on held-out demos.
void AddTracksCommand(CLI::App& app);
}  // namespace tts::cli
