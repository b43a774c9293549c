#pragma once
// Pinhole camera maths shared by the renderer and its users. Camera frame as OpenCV: x right,
// y down, z forward, metres. Pixel coordinates (u right, v down) put the centre of pixel
// (i, j) at (i + 0.5, j + 0.5): a point projecting to (u, v) lands in pixel
// (floor(u), floor(v)). (Calibration tools that put pixel centres at integers report cx, cy
// half a pixel smaller; add 0.5 to use them here.)

#include <Eigen/Geometry>
#include <optional>

#include "robots/camera_frame.h"

namespace tts::vision {

// OpenGL clip coordinates from camera-frame points, for a viewport of K.width x K.height.
// Window coordinates come out as (x_win, y_win) = (u, v), so framebuffer row j holds image
// row j and glReadPixels returns the top row first. NDC z is -1 at near_m, +1 at far_m.
// Faces seen counter-clockwise from outside appear clockwise in this window space.
// Throws std::invalid_argument unless fx, fy > 0, width, height > 0 and 0 < near < far.
Eigen::Matrix4d ClipFromCamera(const robots::Intrinsics& K, double near_m, double far_m);

// (u, v) of a camera-frame point; meaningless unless p_cam.z() > 0.
Eigen::Vector2d ProjectFromCamera(const robots::Intrinsics& K, const Eigen::Vector3d& p_cam);

// (u, v) of a world point seen by a camera at world_T_cam (OpenCV camera frame).
Eigen::Vector2d Project(const robots::Intrinsics& K, const Eigen::Isometry3d& world_T_cam,
                        const Eigen::Vector3d& p_world);

// z of a world point in the camera frame, metres: the value a DepthImage stores.
double Depth(const Eigen::Isometry3d& world_T_cam, const Eigen::Vector3d& p_world);

// The world point at pixel coordinates (u, v) with camera-frame depth z = depth_m.
Eigen::Vector3d Unproject(const robots::Intrinsics& K, const Eigen::Isometry3d& world_T_cam, const Eigen::Vector2d& uv,
                          double depth_m);

// The pixel (column, row) that contains (u, v), or nullopt if it lies outside the image.
std::optional<Eigen::Vector2i> PixelOf(const robots::Intrinsics& K, const Eigen::Vector2d& uv);

// world_T_cam for a camera at eye_world looking at target_world, with image "up" (-y) as
// close to up_world as possible. Throws std::invalid_argument if the view is along up_world.
Eigen::Isometry3d LookAt(const Eigen::Vector3d& eye_world, const Eigen::Vector3d& target_world,
                         const Eigen::Vector3d& up_world = Eigen::Vector3d::UnitZ());

}  // namespace tts::vision
