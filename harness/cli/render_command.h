#pragma once
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "robots/camera_frame.h"

namespace tts::cli {
// `tts render --scene FILE --out DIR`: PNGs of both camera views.
void AddRenderCommand(CLI::App& app);

// Writes <dir>/<prefix><view>_{rgb,depth,depth_mm,seg}.png for every frame; returns the paths.
std::vector<std::string> WriteViews(const std::vector<robots::CameraFrame>& frames, const std::string& dir,
                                    const std::string& prefix = "");
}  // namespace tts::cli
