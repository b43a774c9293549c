#pragma once
// Where a controller's images come from: rendered in simulation, RealSense on hardware.

#include <vector>

#include "robots/camera_frame.h"

namespace tts::robots {

class CameraSource {
 public:
  virtual ~CameraSource() = default;
  // One frame of every camera, in a fixed order (third-person first, then eye-in-hand),
  // valid until the next Capture (the images are reused: fresh 1280×720 buffers cost more
  // than rendering into them).
  virtual const std::vector<CameraFrame>& Capture() = 0;
};

}  // namespace tts::robots
