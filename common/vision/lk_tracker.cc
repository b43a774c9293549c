#include "common/vision/lk_tracker.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

namespace tts::vision {
namespace {

// Our pixel centres are at i + 0.5, OpenCV's at i.
constexpr float kToCv = -0.5f;

void CheckOptions(const LkOptions& o) {
  if (o.window_px < 3 || o.window_px % 2 == 0 || o.pyramid_levels < 0 || !(o.fb_threshold_px > 0) ||
      o.max_iterations < 1 || !(o.epsilon_px >= 0) || !(o.min_eigen_threshold >= 0) || !(o.max_patch_error >= 0))
    throw std::invalid_argument(
        "TrackLucasKanade: expected an odd window_px >= 3, pyramid_levels >= 0, fb_threshold_px > 0, "
        "max_iterations >= 1 and epsilon_px, min_eigen_threshold, max_patch_error >= 0, got window_px=" +
        std::to_string(o.window_px) + " pyramid_levels=" + std::to_string(o.pyramid_levels) +
        " fb_threshold_px=" + std::to_string(o.fb_threshold_px) +
        " max_iterations=" + std::to_string(o.max_iterations) + " epsilon_px=" + std::to_string(o.epsilon_px) +
        " min_eigen_threshold=" + std::to_string(o.min_eigen_threshold) +
        " max_patch_error=" + std::to_string(o.max_patch_error));
}

cv::Mat Grey(const robots::RgbImage* img, size_t index, int width, int height) {
  const std::string where = "TrackLucasKanade: frame " + std::to_string(index);
  if (img == nullptr || img->empty()) throw std::invalid_argument(where + ": expected an image, got none");
  if (img->width != width || img->height != height || img->data.size() != static_cast<size_t>(width) * height * 3)
    throw std::invalid_argument(where + ": expected " + std::to_string(width) + "x" + std::to_string(height) +
                                " RGB like frame 0, got " + std::to_string(img->width) + "x" +
                                std::to_string(img->height) + " with " + std::to_string(img->data.size()) + " values");
  const cv::Mat rgb(height, width, CV_8UC3, const_cast<uint8_t*>(img->data.data()));
  cv::Mat grey;
  cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
  return grey;
}

bool Inside(float u, float v, int width, int height) {
  return std::isfinite(u) && std::isfinite(v) && u >= 0 && u < width && v >= 0 && v < height;
}

}  // namespace

Tracks TrackLucasKanade(const std::vector<const robots::RgbImage*>& frames, const std::vector<SeedPoint>& seeds,
                        const LkOptions& options) {
  CheckOptions(options);
  const int n = static_cast<int>(seeds.size());
  Tracks tracks(static_cast<int>(frames.size()), n);
  for (int p = 0; p < n; ++p) tracks.instance[p] = static_cast<int8_t>(seeds[p].instance);
  if (frames.empty()) return tracks;
  const int width = frames[0] ? frames[0]->width : 0, height = frames[0] ? frames[0]->height : 0;

  for (int p = 0; p < n; ++p) {
    tracks.SetUv(0, p, seeds[p].u, seeds[p].v);
    tracks.SetFlag(0, p, Inside(seeds[p].u, seeds[p].v, width, height));
  }

  const cv::Size window(options.window_px, options.window_px);
  const cv::TermCriteria criteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, options.max_iterations,
                                  options.epsilon_px);
  cv::Mat prev = Grey(frames[0], 0, width, height);
  for (int t = 0; t + 1 < tracks.frames; ++t) {
    cv::Mat next = Grey(frames[t + 1], t + 1, width, height);
    std::vector<int> active;
    std::vector<cv::Point2f> from;
    for (int p = 0; p < n; ++p) {
      // Lost points keep their last good uv.
      tracks.SetUv(t + 1, p, tracks.u(t, p), tracks.v(t, p));
      if (!tracks.Flag(t, p)) continue;
      active.push_back(p);
      from.emplace_back(tracks.u(t, p) + kToCv, tracks.v(t, p) + kToCv);
    }
    if (!active.empty()) {
      std::vector<cv::Point2f> to, back;
      std::vector<uint8_t> status_fwd, status_bwd;
      std::vector<float> patch_error, unused;
      cv::calcOpticalFlowPyrLK(prev, next, from, to, status_fwd, patch_error, window, options.pyramid_levels, criteria,
                               0, options.min_eigen_threshold);
      cv::calcOpticalFlowPyrLK(next, prev, to, back, status_bwd, unused, window, options.pyramid_levels, criteria, 0,
                               options.min_eigen_threshold);
      for (size_t i = 0; i < active.size(); ++i) {
        const float u = to[i].x - kToCv, v = to[i].y - kToCv;
        const double round_trip_px = std::hypot(back[i].x - from[i].x, back[i].y - from[i].y);
        const bool ok = status_fwd[i] && status_bwd[i] && round_trip_px <= options.fb_threshold_px &&
                        Inside(u, v, width, height) &&
                        (options.max_patch_error <= 0 || patch_error[i] <= options.max_patch_error);
        if (!ok) continue;
        tracks.SetUv(t + 1, active[i], u, v);
        tracks.SetFlag(t + 1, active[i], true);
      }
    }
    prev = next;
  }
  return tracks;
}

}  // namespace tts::vision
