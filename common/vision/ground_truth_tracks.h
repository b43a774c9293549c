#pragma once
// Ground-truth tracks of a segment, from the simulator's state: each seed becomes a point fixed
// to its instance, which is then projected into every frame of the segment, with a visibility
// flag from a depth test.

#include <vector>

#include <Eigen/Geometry>

#include "common/vision/point_seeds.h"
#include "common/vision/tracks.h"
#include "robots/camera_frame.h"

namespace tts::vision {

// One frame of a segment in one view. The depth image is borrowed, not owned.
struct GtFrame {
  const robots::DepthImage* depth = nullptr;                      // metres along the optical axis, 0 = no hit
  robots::Intrinsics K;                                           // of the depth image (same size)
  Eigen::Isometry3d world_T_cam = Eigen::Isometry3d::Identity();  // OpenCV camera frame
  Eigen::Isometry3d world_T_x = Eigen::Isometry3d::Identity();    // the transition's x
  Eigen::Isometry3d world_T_y = Eigen::Isometry3d::Identity();    // and y
};

struct GtTrackOptions {
  // A projected point is visible when the depth image at its pixel agrees with its camera-frame
  // z within max(depth_tolerance_m, depth_tolerance_rel * z). The depth was sampled at the
  // pixel's centre, the point lands anywhere in the pixel (up to ~0.7 px away): on a face at
  // 60 degrees to the image plane that is tan(60) * 0.7 * z / f ~ 0.7..1.3 % of z with the 128x128
  // cameras' f ~ 92..164 px, hence 2 %; 5 mm covers the depth buffer's quantisation and the
  // facets of curved shapes at short range. Occluders in these scenes (gripper, other objects)
  // are centimetres nearer, well outside either.
  double depth_tolerance_m = 0.005;
  double depth_tolerance_rel = 0.02;
};

// Tracks of the seeds (same order, same count) over frames (frames[0] = the segment's first
// frame, the one the seeds were placed on).
//  - Anchoring: a seed is unprojected with frames[0]'s depth at its pixel and expressed in its
//    instance's object frame (x_T_point = world_T_x^-1 * point). A seed whose pixel has no
//    depth (0) or lies outside the image cannot be anchored: it is kept, so that point indices
//    match the tracker's, but flagged invisible in every frame with uv = the seed's.
//  - Per frame: point_world = world_T_instance * point_object, projected with K and
//    world_T_cam. visible = its camera-frame z > 0 && (u, v) inside the image && the depth at
//    the pixel containing (u, v) is nonzero and agrees with z (GtTrackOptions) — a nearer
//    depth means an occluder, a farther one that the point is not where the surface is
//    (e.g. a face turned away from the camera).
//  - uv is the projection whenever z > 0, also when invisible (occluded or outside the image:
//    learners may weight such points down rather than drop them); behind the camera (z <= 0)
//    it repeats the previous frame's uv.
// Throws std::invalid_argument if a frame has no depth image, its size does not match K, or a
// seed's instance is not 0 or 1.
Tracks GroundTruthTracks(const std::vector<SeedPoint>& seeds, const std::vector<GtFrame>& frames,
                         const GtTrackOptions& options = {});

}  // namespace tts::vision
