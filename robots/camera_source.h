#pragma once
// Where a controller's images come from: rendered in simulation, RealSense on hardware.

#include <vector>

#include "robots/camera_frame.h"

namespace tts::robots {

class CameraSource {
 public:
  virtual ~CameraSource() = default;
  // One frame of every camera, in a fixed order (third-person first, then eye-in-hand).
  virtual std::vector<CameraFrame> Capture() = 0;
};

}  // namespace tts::robots
