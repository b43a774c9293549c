#pragma once
// PNG files of camera images (libpng). Every failure throws std::runtime_error naming the file.

#include <string>

#include "robots/camera_frame.h"

namespace tts::sensors {

void WritePng(const std::string& path, const robots::RgbImage& image);
// Depth as 16-bit grey in millimetres (0 where nothing was hit), the RealSense convention.
void WriteDepthPng16(const std::string& path, const robots::DepthImage& depth_m);

robots::RgbImage ReadPng(const std::string& path);           // 8-bit RGB files
robots::DepthImage ReadDepthPng16(const std::string& path);  // 16-bit grey, mm -> m

}  // namespace tts::sensors
