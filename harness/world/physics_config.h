#pragma once
// Physics settings of a world: one plain struct, defaults here, the chosen values in
// harness/world/physics.yaml (LoadPhysicsConfig). Contact values follow what makes
// pybullet's Panda grasps hold (see docs/physics.md for how they were tuned).

#include <string>

namespace tts::world {

struct ContactMaterial {
  double lateral_friction = 0.8;
  double spinning_friction = 0.0;
  double rolling_friction = 0.0;
  double restitution = 0.0;
  // Contact stiffness (N/m) and damping (N·s/m); <= 0 keeps Bullet's rigid contacts.
  double contact_stiffness = 0.0;
  double contact_damping = 0.0;
  bool friction_anchor = false;
};

struct PhysicsConfig {
  double time_step_s = 1.0 / 240;
  double gravity_mps2 = 9.81;
  int solver_iterations = 50;
  // The solver stops early once the squared residual of an iteration is below this
  // (pybullet's solverResidualThreshold); 0 always runs every iteration.
  double solver_residual_threshold = 1e-7;
  double erp = 0.2;           // joints and non-contact constraints
  double contact_erp = 0.08;  // Bullet's erp2
  double friction_erp = 0.2;
  bool split_impulse = true;
  // Bodies at rest fall asleep and wake when touched (Bullet's deactivation): deterministic,
  // and a large saving in cluttered scenes.
  bool allow_sleeping = true;
  double split_impulse_threshold_m = -0.02;

  ContactMaterial finger_pads{1.0, 0.1, 0.0, 0.0, 30000.0, 1000.0, true};
  ContactMaterial robot_links{0.5, 0.0, 0.0, 0.0, 0.0, 0.0, false};
  ContactMaterial table{0.8, 0.0, 0.0, 0.0, 0.0, 0.0, false};
  ContactMaterial object_default{0.8, 0.001, 0.0001, 0.0, 0.0, 0.0, true};

  // Arm joint servo: Bullet motor gains (rhs = kp·erp·Δq/dt + kd·Δv + v).
  double arm_kp = 0.2;
  double arm_kd = 1.0;
  // Fraction of the joint velocity limits the sim backend's trajectory uses at most.
  double arm_velocity_scale = 1.0;

  // Gripper: finger motor strength when moving (N per finger) and the defaults of grasp().
  double gripper_move_force_n = 20.0;
  double gripper_default_grasp_force_n = 40.0;
};

// Reads a physics YAML; absent keys keep the defaults above. Throws config::ConfigError.
PhysicsConfig LoadPhysicsConfig(const std::string& path);

}  // namespace tts::world
