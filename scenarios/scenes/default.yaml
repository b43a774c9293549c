# The default scene: a Franka Panda on a table with a few objects in front of it.
# Units: metres, kilograms, radians; colours are r, g, b, a in [0, 1].
# Relative paths are relative to the project's data root (the source tree, or $TTS_DATA_DIR).
physics: harness/world/physics.yaml

robot:
  urdf: robots/franka_panda/panda.urdf
  base: {position: [0, 0, 0], rpy: [0, 0, 0]}
  joints: [0, -0.7853981634, 0, -2.3561944902, 0, 1.5707963268, 0.7853981634]  # ready pose
  gripper_width: 0.08

table:
  centre: [0.35, 0]
  size: [1.4, 1.4]
  thickness: 0.05
  rgba: [0.62, 0.50, 0.38, 1]

cameras:        # both views; intrinsics are the D435i's, scaled to this size
  width: 1280
  height: 720

objects:        # shape: box (size), sphere (radius), cylinder or capsule (radius, length along z)
  - {name: red_cube,    shape: box, size: [0.04, 0.04, 0.04], mass: 0.1, rgba: [0.85, 0.12, 0.12, 1], position: [0.5, 0.0, 0.02]}
  - {name: yellow_cube, shape: box, size: [0.04, 0.04, 0.04], mass: 0.1, rgba: [0.95, 0.80, 0.10, 1], position: [0.58, 0.16, 0.02], rpy: [0, 0, 0.4]}
  - {name: blue_cube,   shape: box, size: [0.04, 0.04, 0.04], mass: 0.1, rgba: [0.15, 0.30, 0.85, 1], position: [0.42, -0.18, 0.02], rpy: [0, 0, -0.3]}
  - {name: green_cylinder, shape: cylinder, radius: 0.02, length: 0.1, mass: 0.2, rgba: [0.20, 0.60, 0.25, 1], position: [0.65, -0.05, 0.02], rpy: [0, 1.5707963268, 0.5]}
  - {name: pink_ball,   shape: sphere, radius: 0.025, mass: 0.1, rgba: [0.95, 0.50, 0.70, 1], position: [0.38, 0.2, 0.025]}
  - {name: potato,      shape: capsule, radius: 0.025, length: 0.03, mass: 0.15, rgba: [0.80, 0.65, 0.30, 1], position: [0.7, 0.22, 0.025], rpy: [1.5707963268, 0, 0.3]}
