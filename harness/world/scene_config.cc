#include "harness/world/scene_config.h"

#include "common/config/data_path.h"
#include "common/config/rpy.h"
#include "common/config/yaml_config.h"
#include "robots/cameras/camera_rig_yaml.h"

namespace tts::world {
namespace {

using config::ConfigNode;

Eigen::Isometry3d ReadPose(const ConfigNode& node) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = node["position"].AsVector<3>();
  if (node.Has("rpy")) {
    const Eigen::Vector3d rpy = node["rpy"].AsVector<3>();
    pose.linear() = config::RpyRotation(rpy);
  }
  return pose;
}

double Positive(const ConfigNode& node) {
  const double v = node.AsDouble();
  if (!(v > 0)) node.Fail("a positive number");
  return v;
}

robots::Geometry ReadShape(const ConfigNode& node) {
  robots::Geometry g;
  const std::string shape = node["shape"].AsString();
  if (shape == "box") {
    g.type = robots::Geometry::Type::kBox;
    g.box_size_m = node["size"].AsVector<3>();
    if (g.box_size_m.minCoeff() <= 0) node["size"].Fail("three positive lengths");
  } else if (shape == "sphere") {
    g.type = robots::Geometry::Type::kSphere;
    g.radius_m = Positive(node["radius"]);
  } else if (shape == "cylinder" || shape == "capsule") {
    g.type = shape == "cylinder" ? robots::Geometry::Type::kCylinder : robots::Geometry::Type::kCapsule;
    g.radius_m = Positive(node["radius"]);
    g.length_m = Positive(node["length"]);
  } else {
    node["shape"].Fail("one of box, sphere, cylinder, capsule");
  }
  return g;
}

Eigen::Vector4d ReadColour(const ConfigNode& node) {
  const Eigen::Vector4d rgba = node.AsVector<4>();
  if (rgba.minCoeff() < 0 || rgba.maxCoeff() > 1) node.Fail("four numbers in [0, 1] (r, g, b, a)");
  return rgba;
}

std::string PhysicsPathOf(const ConfigNode& scene_root) {
  return config::ResolveDataPath(scene_root.Get("physics", std::string("harness/world/physics.yaml")));
}

}  // namespace

std::string ScenePhysicsPath(const std::string& scene_path) { return PhysicsPathOf(ConfigNode::LoadFile(scene_path)); }

SceneConfig LoadSceneConfig(const std::string& path) {
  const ConfigNode root = ConfigNode::LoadFile(path);
  root.RequireOnlyKeys({"physics", "robot", "table", "cameras", "objects"});
  SceneConfig scene;
  WorldConfig& w = scene.world;
  w.physics = LoadPhysicsConfig(PhysicsPathOf(root));

  const ConfigNode robot = root["robot"];
  robot.RequireOnlyKeys({"urdf", "base", "joints", "gripper_width"});
  w.robot_urdf = config::ResolveDataPath(robot["urdf"].AsString());
  if (robot.Has("base")) {
    robot["base"].RequireOnlyKeys({"position", "rpy"});
    w.world_T_robot_base = ReadPose(robot["base"]);
  }
  scene.initial_joints = robot["joints"].AsVector<7>();
  scene.initial_gripper_width_m = robot.Get("gripper_width", scene.initial_gripper_width_m);
  if (scene.initial_gripper_width_m < 0 || scene.initial_gripper_width_m > 0.08)
    robot["gripper_width"].Fail("a width in [0, 0.08] m");

  if (root.Has("table")) {
    const ConfigNode t = root["table"];
    t.RequireOnlyKeys({"centre", "size", "thickness", "rgba"});
    if (t.Has("centre")) w.table_centre_m = t["centre"].AsVector<2>();
    if (t.Has("size")) w.table_size_m = t["size"].AsVector<2>();
    if (t.Has("thickness")) w.table_thickness_m = Positive(t["thickness"]);
    if (t.Has("rgba")) w.table_rgba = ReadColour(t["rgba"]);
  }
  if (root.Has("cameras")) scene.cameras = robots::ReadCameraRig(root["cameras"], scene.cameras);
  if (root.Has("objects")) {
    const ConfigNode objects = root["objects"];
    if (!objects.IsSequence()) objects.Fail("a list of objects");
    for (size_t i = 0; i < objects.size(); ++i) {
      const ConfigNode o = objects[i];
      o.RequireOnlyKeys({"name", "shape", "size", "radius", "length", "mass", "rgba", "position", "rpy", "friction"});
      ObjectSpec spec;
      spec.name = o["name"].AsString();
      for (const ObjectSpec& other : scene.objects)
        if (other.name == spec.name) o["name"].Fail("a name not used by another object");
      spec.geometry = ReadShape(o);
      spec.mass_kg = o.Get("mass", spec.mass_kg);
      if (spec.mass_kg < 0) o["mass"].Fail("a mass >= 0 kg (0: static)");
      if (o.Has("rgba")) spec.rgba = ReadColour(o["rgba"]);
      spec.pose = ReadPose(o);
      if (o.Has("friction")) {
        ContactMaterial m = w.physics.object_default;
        m.lateral_friction = o["friction"].AsDouble();
        spec.material = m;
      }
      scene.objects.push_back(spec);
    }
  }
  return scene;
}

}  // namespace tts::world
