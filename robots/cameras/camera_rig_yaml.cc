#include "robots/cameras/camera_rig_yaml.h"

#include <algorithm>

#include "common/config/rpy.h"
#include "common/vision/camera_model.h"

namespace tts::robots {
namespace {

using config::ConfigNode;

double Positive(const ConfigNode& node, const std::string& what) {
  const double v = node.AsDouble();
  if (!(v > 0)) node.Fail(what);
  return v;
}

double Probability(const ConfigNode& node) {
  const double v = node.AsDouble();
  if (v < 0 || v > 1) node.Fail("a probability in [0, 1]");
  return v;
}

Eigen::Isometry3d ReadPose(const ConfigNode& pose) {
  pose.RequireOnlyKeys({"position", "look_at", "up", "rpy"});
  const Eigen::Vector3d position = pose["position"].AsVector<3>();
  if (pose.Has("look_at") == pose.Has("rpy")) pose.Fail("a map with position and either look_at (and up) or rpy");
  if (pose.Has("rpy")) {
    if (pose.Has("up")) pose["up"].Fail("no 'up' beside rpy (up goes with look_at)");
    const Eigen::Vector3d rpy = pose["rpy"].AsVector<3>();
    Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
    m.linear() = config::RpyRotation(rpy);
    m.translation() = position;
    return m;
  }
  const Eigen::Vector3d target = pose["look_at"].AsVector<3>();
  const Eigen::Vector3d up = pose.Has("up") ? pose["up"].AsVector<3>() : Eigen::Vector3d::UnitZ();
  try {
    return vision::LookAt(position, target, up);
  } catch (const std::invalid_argument&) {
    pose.Fail("a look_at point away from position, not straight along up");
  }
}

Intrinsics ReadIntrinsics(const ConfigNode& node) {
  if (!node.IsMap()) {
    if (node.AsString() == "d435i") return D435iNativeIntrinsics();
    node.Fail("d435i, or a map {width, height, fx, fy, cx, cy} at the native size");
  }
  node.RequireOnlyKeys({"width", "height", "fx", "fy", "cx", "cy"});
  Intrinsics K;
  K.width = node["width"].AsInt();
  K.height = node["height"].AsInt();
  if (K.width < 8 || K.width > 8192) node["width"].Fail("a native width in [8, 8192] px");
  if (K.height < 8 || K.height > 8192) node["height"].Fail("a native height in [8, 8192] px");
  K.fx = Positive(node["fx"], "a positive focal length (px)");
  K.fy = Positive(node["fy"], "a positive focal length (px)");
  K.cx = node["cx"].AsDouble();
  K.cy = node["cy"].AsDouble();
  if (K.cx < 0 || K.cx > K.width) node["cx"].Fail("a principal point inside the image (0..width px)");
  if (K.cy < 0 || K.cy > K.height) node["cy"].Fail("a principal point inside the image (0..height px)");
  return K;
}

CameraNoise ReadNoise(const ConfigNode& node, CameraNoise noise) {
  node.RequireOnlyKeys({"rgb_std", "depth_std_per_m2", "depth_edge_hole_probability", "depth_edge_jump"});
  if (node.Has("rgb_std")) {
    noise.rgb_std = node["rgb_std"].AsDouble();
    if (noise.rgb_std < 0 || noise.rgb_std > 128) node["rgb_std"].Fail("a standard deviation in [0, 128] levels");
  }
  if (node.Has("depth_std_per_m2")) {
    noise.depth_std_per_m2 = node["depth_std_per_m2"].AsDouble();
    if (noise.depth_std_per_m2 < 0 || noise.depth_std_per_m2 > 1)
      node["depth_std_per_m2"].Fail("a coefficient in [0, 1] m per m² (sigma = k z²)");
  }
  if (node.Has("depth_edge_hole_probability"))
    noise.depth_edge_hole_probability = Probability(node["depth_edge_hole_probability"]);
  if (node.Has("depth_edge_jump")) noise.depth_edge_jump_m = Positive(node["depth_edge_jump"], "a positive jump (m)");
  return noise;
}

void ReadCamera(const ConfigNode& node, bool is_new, CameraSpec* c) {
  node.RequireOnlyKeys({"name", "mount", "pose", "intrinsics", "near", "far", "noise"});
  if (is_new)
    for (const char* key : {"mount", "pose", "intrinsics"})
      if (!node.Has(key)) node.Fail(std::string("a new camera with '") + key + "' (it is in no rig yet)");
  if (node.Has("mount")) {
    c->mount = node["mount"].AsString();
    if (c->mount.empty()) node["mount"].Fail("world, hand or a link name");
  }
  if (node.Has("pose")) c->mount_T_cam = ReadPose(node["pose"]);
  if (node.Has("intrinsics")) c->native = ReadIntrinsics(node["intrinsics"]);
  if (node.Has("near")) c->near_m = Positive(node["near"], "a positive distance (m)");
  if (node.Has("far")) c->far_m = Positive(node["far"], "a positive distance (m)");
  if (!(c->far_m > c->near_m)) node.Fail("far > near");
  if (node.Has("noise")) c->noise = ReadNoise(node["noise"], c->noise);
}

nlohmann::ordered_json PoseJson(const Eigen::Isometry3d& m) {
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (int r = 0; r < 4; ++r) rows.push_back({m(r, 0), m(r, 1), m(r, 2), m(r, 3)});
  return rows;
}

}  // namespace

std::vector<CameraSpec> ReadCameraRig(const ConfigNode& cameras, std::vector<CameraSpec> rig) {
  cameras.RequireOnlyKeys({"width", "height", "rig"});
  if (cameras.Has("rig")) {
    const ConfigNode list = cameras["rig"];
    if (!list.IsSequence()) list.Fail("a list of cameras");
    for (size_t i = 0; i < list.size(); ++i) {
      const ConfigNode node = list[i];
      const std::string name = node["name"].AsString();
      if (name.empty()) node["name"].Fail("a camera name");
      for (size_t j = 0; j < i; ++j)
        if (list[j]["name"].AsString() == name) node["name"].Fail("a name not given twice in the rig");
      auto it = std::find_if(rig.begin(), rig.end(), [&](const CameraSpec& c) { return c.name == name; });
      const bool is_new = it == rig.end();
      if (is_new) {
        rig.emplace_back();
        rig.back().name = name;
        it = rig.end() - 1;
      }
      ReadCamera(node, is_new, &*it);
    }
  }
  int width = rig.empty() ? 128 : rig.front().width, height = rig.empty() ? 128 : rig.front().height;
  width = cameras.Get("width", width);
  height = cameras.Get("height", height);
  if (width < 8 || width > 4096) cameras["width"].Fail("a width in [8, 4096] px");
  if (height < 8 || height > 4096) cameras["height"].Fail("a height in [8, 4096] px");
  SetOutputSize(&rig, width, height);
  return rig;
}

nlohmann::ordered_json CameraRigJson(const std::vector<CameraSpec>& rig) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const CameraSpec& c : rig) {
    const Intrinsics& n = c.native;
    out.push_back(
        {{"name", c.name},
         {"mount", c.mount},
         {"mount_T_cam", PoseJson(c.mount_T_cam)},
         {"native", {{"width", n.width}, {"height", n.height}, {"fx", n.fx}, {"fy", n.fy}, {"cx", n.cx}, {"cy", n.cy}}},
         {"width", c.width},
         {"height", c.height},
         {"near", c.near_m},
         {"far", c.far_m},
         {"noise",
          {{"rgb_std", c.noise.rgb_std},
           {"depth_std_per_m2", c.noise.depth_std_per_m2},
           {"depth_edge_hole_probability", c.noise.depth_edge_hole_probability},
           {"depth_edge_jump", c.noise.depth_edge_jump_m}}}});
  }
  return out;
}

}  // namespace tts::robots
