#pragma once
// Point tracks over one segment of a demo, as ground truth or a tracker gives them: one (u, v)
// and one flag per (frame, point), and the instance each point was seeded on.
//
// Pixel coordinates follow common/vision/camera_model.h: u right, v down, the centre of pixel
// (i, j) at (i + 0.5, j + 0.5). (OpenCV puts pixel centres at integers; lk_tracker.cc converts.)

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace tts::vision {

struct Tracks {
  int frames = 0;
  int points = 0;
  std::vector<float> uv;         // frames * points * 2: uv[(f * points + p) * 2 + {0: u, 1: v}], px
  std::vector<uint8_t> flag;     // frames * points: ground truth = visible, tracker = still tracked
  std::vector<int8_t> instance;  // points: 0 = the transition's x, 1 = its y

  Tracks() = default;
  Tracks(int num_frames, int num_points)
      : frames(num_frames),
        points(num_points),
        uv(static_cast<size_t>(num_frames) * num_points * 2, 0.0f),
        flag(static_cast<size_t>(num_frames) * num_points, 0),
        instance(static_cast<size_t>(num_points), 0) {
    if (num_frames < 0 || num_points < 0)
      throw std::invalid_argument("Tracks: expected frames, points >= 0, got " + std::to_string(num_frames) + ", " +
                                  std::to_string(num_points));
  }

  size_t Index(int f, int p) const { return static_cast<size_t>(f) * points + p; }
  float u(int f, int p) const { return uv[Index(f, p) * 2]; }
  float v(int f, int p) const { return uv[Index(f, p) * 2 + 1]; }
  void SetUv(int f, int p, float u_px, float v_px) {
    uv[Index(f, p) * 2] = u_px;
    uv[Index(f, p) * 2 + 1] = v_px;
  }
  bool Flag(int f, int p) const { return flag[Index(f, p)] != 0; }
  void SetFlag(int f, int p, bool on) { flag[Index(f, p)] = on ? 1 : 0; }
};

}  // namespace tts::vision
