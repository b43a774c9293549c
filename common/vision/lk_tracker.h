#pragma once
// Tracks from images alone: OpenCV's pyramidal Lucas-Kanade, frame to frame, with a
// forward-backward check. It needs nothing but the RGB frames and the seeds, so the same code
// runs on rendered segments and on real videos; its error against GroundTruthTracks is what
// track_error.h reports.

#include <vector>

#include "common/vision/point_seeds.h"
#include "common/vision/tracks.h"
#include "robots/camera_frame.h"

namespace tts::vision {

// Defaults chosen for the harness's 128x128 views, where an object spans ~10-30 px:
//  - window_px 11: big enough for a well-conditioned gradient matrix on the renderer's smooth
//    shading, small enough to stay mostly on one object (a 21 px window would straddle the
//    object and the table, which move differently).
//  - pyramid_levels 2 (OpenCV maxLevel; levels of 128, 64, 32 px): captures ~window/2 * 2^2
//    = 20 px of motion per frame, far more than an arm moves in one frame at 15-30 Hz. A third
//    level would be 16 px across, smaller than the window, and only adds aliasing.
//  - fb_threshold_px 1.0: a correct track of textured content comes back within ~0.1 px; one
//    that slid onto another surface or into a flat region does not come back at all.
//  - 30 iterations or a step below 0.01 px (OpenCV's defaults).
//  - min_eigen_threshold 1e-5, a tenth of OpenCV's default: the renderer's surface mottle on
//    a dark saturated face (a red block filling the wrist camera) gives gradients that fail
//    1e-4 although they track well; measured on ss_seen demos, the wrist view's lost points
//    fell from 66% to 54% and its median error from 0.50 to 0.39 px (third person unchanged),
//    while truly flat patches still fail it and the forward-backward check still guards.
//  - max_patch_error 0 (off): an optional appearance check on top of the forward-backward
//    one. On a smooth synthetic texture a correct step has a patch error of ~0.3-1.2 grey
//    levels, while the ~5 % of points that pass the forward-backward check after the content
//    changed under them have 12-34; a threshold of ~8 drops those. Off by default because
//    real footage (noise, blur, lighting) needs its own calibration.
struct LkOptions {
  int window_px = 11;      // side of the square window, odd, >= 3
  int pyramid_levels = 2;  // 0 = no pyramid
  double fb_threshold_px = 1.0;
  int max_iterations = 30;
  double epsilon_px = 0.01;
  double min_eigen_threshold = 1e-5;
  // > 0: also lost when the forward step's mean absolute grey difference between the window
  // at t and at t+1 (OpenCV's err, grey levels 0-255) exceeds it. 0 = no such check.
  double max_patch_error = 0;
};

// Tracks of the seeds (same order, same count) over frames (frames[0] = the frame the seeds
// were placed on; all frames the same size).
//  - flag = still tracked. At frame 0 a seed is tracked iff it lies inside the image.
//  - Per step t -> t+1, each tracked point is tracked forward to t+1 and its result back to t;
//    it is lost if either direction fails (OpenCV status 0, e.g. the minimum-eigenvalue test
//    on a flat patch), the round trip misses its start by more than fb_threshold_px, or the
//    point at t+1 is outside the image [0, width) x [0, height) or not finite.
//  - Lost is final: the point stays lost for the rest of the segment (flag 0) and its uv keeps
//    the last position where it was tracked.
// Colour is reduced to grey (OpenCV's RGB -> grey weights) before tracking.
// Throws std::invalid_argument on a null or empty frame, frames of different sizes, or bad
// options.
Tracks TrackLucasKanade(const std::vector<const robots::RgbImage*>& frames, const std::vector<SeedPoint>& seeds,
                        const LkOptions& options = {});

}  // namespace tts::vision
