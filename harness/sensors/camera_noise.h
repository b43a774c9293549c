#pragma once
// Sensor noise on rendered frames (robots::CameraNoise): Gaussian colour noise, D435i-like
// depth noise growing with z², and holes (depth 0) on depth edges. Every draw comes from the
// generator given, which the episode seeds.

#include <random>

#include "robots/camera_frame.h"
#include "robots/cameras/camera_spec.h"

namespace tts::sensors {

void ApplyCameraNoise(const robots::CameraNoise& noise, std::mt19937_64* rng, robots::CameraFrame* frame);

}  // namespace tts::sensors
