# Safety limits of the Franka Panda for the safety layer (robots/safety/safe_backend.h) in front
# of every backend, simulated or real. Joint figures are Franka's published limits (libfranka's
# control-parameters documentation); the rest are this project's choices for a Panda on a
# table, in the robot base frame (panda_link0), metres, radians, seconds. docs/hardware.md says
# how to change them (copy this file and pass it with --safety FILE).
joints:
  lower: [-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973]   # rad
  upper: [ 2.8973,  1.7628,  2.8973, -0.0698,  2.8973,  3.7525,  2.8973]   # rad
  margin: 0.02                                                               # rad kept free at both ends
  velocity: [2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61]                   # rad/s
  acceleration: [15, 7.5, 10, 12.5, 15, 20, 20]                              # rad/s²
  jerk: [7500, 3750, 5000, 6250, 7500, 10000, 10000]                         # rad/s³
tcp:
  workspace_min: [-0.10, -0.75, -0.05]   # m: a box in front of and around the robot
  workspace_max: [ 1.00,  0.75,  1.20]
  table_z: 0.0                           # m: the table's top plane
  table_clearance: 0.005                 # m: the TCP target stays this far above it
  max_speed: 1.0                         # m/s of the commanded TCP target
  max_jump: 0.25                         # m: a target this far from the last accepted one is refused
  max_jump_rotation: 1.5                 # rad: the same for the orientation
watchdog:
  missed_periods: 5                      # the arm is stopped after this many control periods without a command
