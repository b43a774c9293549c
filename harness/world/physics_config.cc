#include "harness/world/physics_config.h"

#include "common/config/yaml_config.h"

namespace tts::world {
namespace {

ContactMaterial ReadMaterial(const config::ConfigNode& node, ContactMaterial m) {
  node.RequireOnlyKeys({"lateral_friction", "spinning_friction", "rolling_friction", "restitution", "contact_stiffness",
                        "contact_damping", "friction_anchor"});
  m.lateral_friction = node.Get("lateral_friction", m.lateral_friction);
  m.spinning_friction = node.Get("spinning_friction", m.spinning_friction);
  m.rolling_friction = node.Get("rolling_friction", m.rolling_friction);
  m.restitution = node.Get("restitution", m.restitution);
  m.contact_stiffness = node.Get("contact_stiffness", m.contact_stiffness);
  m.contact_damping = node.Get("contact_damping", m.contact_damping);
  m.friction_anchor = node.Get("friction_anchor", m.friction_anchor);
  return m;
}

}  // namespace

PhysicsConfig LoadPhysicsConfig(const std::string& path) {
  const config::ConfigNode root = config::ConfigNode::LoadFile(path);
  root.RequireOnlyKeys({"time_step_s", "gravity_mps2", "solver_iterations", "solver_residual_threshold",
                        "allow_sleeping", "erp", "contact_erp", "friction_erp", "split_impulse",
                        "split_impulse_threshold_m", "materials", "arm", "gripper"});
  PhysicsConfig c;
  c.time_step_s = root.Get("time_step_s", c.time_step_s);
  if (c.time_step_s <= 0 || c.time_step_s > 0.02) root["time_step_s"].Fail("a step in (0, 0.02] s");
  c.gravity_mps2 = root.Get("gravity_mps2", c.gravity_mps2);
  c.solver_iterations = root.Get("solver_iterations", c.solver_iterations);
  if (c.solver_iterations < 1) root["solver_iterations"].Fail("a positive whole number");
  c.solver_residual_threshold = root.Get("solver_residual_threshold", c.solver_residual_threshold);
  c.allow_sleeping = root.Get("allow_sleeping", c.allow_sleeping);
  c.erp = root.Get("erp", c.erp);
  c.contact_erp = root.Get("contact_erp", c.contact_erp);
  c.friction_erp = root.Get("friction_erp", c.friction_erp);
  c.split_impulse = root.Get("split_impulse", c.split_impulse);
  c.split_impulse_threshold_m = root.Get("split_impulse_threshold_m", c.split_impulse_threshold_m);
  if (root.Has("materials")) {
    const config::ConfigNode m = root["materials"];
    m.RequireOnlyKeys({"finger_pads", "robot_links", "table", "object_default"});
    if (m.Has("finger_pads")) c.finger_pads = ReadMaterial(m["finger_pads"], c.finger_pads);
    if (m.Has("robot_links")) c.robot_links = ReadMaterial(m["robot_links"], c.robot_links);
    if (m.Has("table")) c.table = ReadMaterial(m["table"], c.table);
    if (m.Has("object_default")) c.object_default = ReadMaterial(m["object_default"], c.object_default);
  }
  if (root.Has("arm")) {
    const config::ConfigNode a = root["arm"];
    a.RequireOnlyKeys({"kp", "kd", "velocity_scale"});
    c.arm_kp = a.Get("kp", c.arm_kp);
    c.arm_kd = a.Get("kd", c.arm_kd);
    c.arm_velocity_scale = a.Get("velocity_scale", c.arm_velocity_scale);
  }
  if (root.Has("gripper")) {
    const config::ConfigNode g = root["gripper"];
    g.RequireOnlyKeys({"move_force_n", "default_grasp_force_n"});
    c.gripper_move_force_n = g.Get("move_force_n", c.gripper_move_force_n);
    c.gripper_default_grasp_force_n = g.Get("default_grasp_force_n", c.gripper_default_grasp_force_n);
  }
  return c;
}

}  // namespace tts::world
