#pragma once
// The camera rig in YAML (docs/cameras.md is the schema), for scene files, scenario files
// (which override their scene's rig) and a real robot's calibrated cameras:
//
//   cameras:
//     width: 128            # output size of every camera, px
//     height: 128
//     rig:                  # optional: cameras to add, or to change by name
//       - name: third_person
//         mount: world      # world | hand | a link of the robot's URDF
//         pose: {position: [1.0, 0.0, 0.8], look_at: [0.48, 0.0, 0.05], up: [0, 0, 1]}
//               # or {position: [...], rpy: [...]}: the OpenCV camera frame in the mount frame
//         intrinsics: d435i  # or {width, height, fx, fy, cx, cy} at the native size
//         near: 0.01
//         far: 5.0
//         noise: {rgb_std: 2, depth_std_per_m2: 0.002, depth_edge_hole_probability: 0.3}
//
// An entry whose name is in the rig already changes only the keys it gives; a new name adds a
// camera and must give mount, pose and intrinsics. Errors are config::ConfigError naming the
// file, the key path and what was expected.

#include <vector>

#include <nlohmann/json.hpp>

#include "common/config/yaml_config.h"
#include "robots/cameras/camera_spec.h"

namespace tts::robots {

// `base` changed by a `cameras:` map (width, height, rig).
std::vector<CameraSpec> ReadCameraRig(const config::ConfigNode& cameras, std::vector<CameraSpec> base);

// The rig as plain data, every value explicit (for result records and datasets): the inverse
// of ReadCameraRig, with the pose as a 4×4 row-major mount_T_cam and the native intrinsics
// spelled out.
nlohmann::ordered_json CameraRigJson(const std::vector<CameraSpec>& rig);

}  // namespace tts::robots
