#include "common/vision/ground_truth_tracks.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "common/vision/camera_model.h"

namespace tts::vision {
namespace {

void CheckFrame(const GtFrame& f, size_t index) {
  const std::string where = "GroundTruthTracks: frame " + std::to_string(index);
  if (f.depth == nullptr) throw std::invalid_argument(where + ": expected a depth image, got none");
  if (f.depth->width != f.K.width || f.depth->height != f.K.height ||
      f.depth->data.size() != static_cast<size_t>(f.depth->width) * f.depth->height)
    throw std::invalid_argument(where + ": expected a " + std::to_string(f.K.width) + "x" + std::to_string(f.K.height) +
                                " depth image (K), got " + std::to_string(f.depth->width) + "x" +
                                std::to_string(f.depth->height) + " with " + std::to_string(f.depth->data.size()) +
                                " values");
}

}  // namespace

Tracks GroundTruthTracks(const std::vector<SeedPoint>& seeds, const std::vector<GtFrame>& frames,
                         const GtTrackOptions& options) {
  for (size_t i = 0; i < frames.size(); ++i) CheckFrame(frames[i], i);
  const int n = static_cast<int>(seeds.size());
  Tracks tracks(static_cast<int>(frames.size()), n);
  for (int p = 0; p < n; ++p) {
    if (seeds[p].instance != 0 && seeds[p].instance != 1)
      throw std::invalid_argument("GroundTruthTracks: seed " + std::to_string(p) +
                                  ": expected instance 0 (x) or 1 (y), got " + std::to_string(seeds[p].instance));
    tracks.instance[p] = static_cast<int8_t>(seeds[p].instance);
  }
  if (frames.empty()) return tracks;

  const auto object_pose = [](const GtFrame& f, int instance) -> const Eigen::Isometry3d& {
    return instance == 0 ? f.world_T_x : f.world_T_y;
  };

  // Anchor every seed to its instance with frame 0's depth.
  const GtFrame& f0 = frames[0];
  std::vector<std::optional<Eigen::Vector3d>> p_object(n);
  for (int p = 0; p < n; ++p) {
    const Eigen::Vector2d uv(seeds[p].u, seeds[p].v);
    const std::optional<Eigen::Vector2i> px = vision::PixelOf(f0.K, uv);
    if (!px) continue;
    const float z = f0.depth->at(px->x(), px->y());
    if (!(z > 0) || !std::isfinite(z)) continue;
    const Eigen::Vector3d p_world = vision::Unproject(f0.K, f0.world_T_cam, uv, z);
    p_object[p] = object_pose(f0, seeds[p].instance).inverse() * p_world;
  }

  for (int f = 0; f < tracks.frames; ++f) {
    const GtFrame& fr = frames[f];
    const Eigen::Isometry3d cam_T_world = fr.world_T_cam.inverse();
    for (int p = 0; p < n; ++p) {
      if (!p_object[p]) {
        tracks.SetUv(f, p, seeds[p].u, seeds[p].v);
        continue;
      }
      const Eigen::Vector3d p_cam = cam_T_world * (object_pose(fr, seeds[p].instance) * *p_object[p]);
      if (!(p_cam.z() > 0)) {
        const int prev = std::max(f - 1, 0);
        tracks.SetUv(f, p, f == 0 ? seeds[p].u : tracks.u(prev, p), f == 0 ? seeds[p].v : tracks.v(prev, p));
        continue;
      }
      const Eigen::Vector2d uv = vision::ProjectFromCamera(fr.K, p_cam);
      tracks.SetUv(f, p, static_cast<float>(uv.x()), static_cast<float>(uv.y()));
      const std::optional<Eigen::Vector2i> px = vision::PixelOf(fr.K, uv);
      if (!px) continue;
      const double depth = fr.depth->at(px->x(), px->y());
      const double tolerance = std::max(options.depth_tolerance_m, options.depth_tolerance_rel * p_cam.z());
      tracks.SetFlag(f, p, depth > 0 && std::abs(depth - p_cam.z()) <= tolerance);
    }
  }
  return tracks;
}

}  // namespace tts::vision
