# Physics settings of every simulated world (harness/world/physics_config.h documents each
# key; absent keys keep those defaults). Values follow the defaults of pybullet's Panda grasp
# examples (bullet3's examples/pybullet: dt 1/240, 50 solver iterations, contact ERP 0.08,
# friction ERP 0.2); docs/physics.md records how they were checked here.
time_step_s: 0.004166666666666667   # 240 Hz
gravity_mps2: 9.81
solver_iterations: 50
solver_residual_threshold: 1.0e-7   # stop iterating once converged
allow_sleeping: true
erp: 0.2
contact_erp: 0.08
friction_erp: 0.2
split_impulse: true
split_impulse_threshold_m: -0.02

materials:
  finger_pads:
    lateral_friction: 1.0
    spinning_friction: 0.1
    contact_stiffness: 30000
    contact_damping: 1000
    friction_anchor: true
  robot_links:
    lateral_friction: 0.5
  table:
    lateral_friction: 0.8
  object_default:
    lateral_friction: 0.8
    spinning_friction: 0.001
    rolling_friction: 0.0001
    friction_anchor: true

arm:
  kp: 0.2
  kd: 1.0
  velocity_scale: 1.0

gripper:
  move_force_n: 20
  default_grasp_force_n: 40
