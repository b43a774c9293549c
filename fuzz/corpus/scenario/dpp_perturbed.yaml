# Diverse pick-and-place, perturbed (Table I "DPP Perturbed"): as dpp_seen, but right after
# the first target is grasped and lifted it is taken out of the gripper and put back on the
# table at a random free spot; the controller must notice and grasp it again.
# Every key: docs/scenarios.md.
family: dpp
setting: perturbed
scene: scenarios/scenes/default.yaml
time_limit_s: 150
success_hold_s: 1.0
cameras: {width: 128, height: 128}
seeds: {base: 7000}
instruction: "put {placements}"

regions:
  - {name: objects_area, centre: [0.40, 0.0], size: [0.20, 0.44]}
  # Where a snatched target is put back: wider than objects_area, since the hand, low over
  # the table at that moment, keeps part of it busy.
  - {name: snatch_area, centre: [0.42, 0.0], size: [0.30, 0.56]}

containers:                      # open boxes: floor + 4 walls, static
  - {name: blue_box, label: blue box, inner_size: [0.16, 0.16], height: 0.06, wall: 0.01,
     rgba: [0.15, 0.35, 0.85, 1], position: [0.61, 0.17]}
  - {name: green_box, label: green box, inner_size: [0.16, 0.16], height: 0.06, wall: 0.01,
     rgba: [0.15, 0.65, 0.30, 1], position: [0.61, -0.17]}

specifications:
  - name: vegetables
    place:
      - {object: bitter_melon, into: blue_box}
      - {object: potato, into: green_box}
  - name: cubes
    place:
      - {object: yellow_cube, into: green_box}
      - {object: red_cube, into: green_box}
      - {object: pink_cube, into: green_box}

objects:                         # capsules lie (rpy turns their axis from z to y)
  - {name: bitter_melon, label: bitter melon, shape: capsule, radius: 0.02, length: 0.10,
     rpy: [1.5707963268, 0, 0], mass: 0.12, rgba: [0.35, 0.65, 0.20, 1], rolling_friction: 0.01,
     region: objects_area}
  - {name: potato, label: potato, shape: capsule, radius: 0.025, length: 0.02,
     rpy: [1.5707963268, 0, 0], mass: 0.15, rgba: [0.85, 0.72, 0.30, 1], rolling_friction: 0.01,
     region: objects_area}
  - {name: yellow_cube, label: yellow cube, shape: box, size: [0.04, 0.04, 0.04], mass: 0.08,
     rgba: [0.95, 0.85, 0.10, 1], region: objects_area}
  - {name: red_cube, label: red cube, shape: box, size: [0.04, 0.04, 0.04], mass: 0.08,
     rgba: [0.85, 0.12, 0.12, 1], region: objects_area}
  - {name: pink_cube, label: pink cube, shape: box, size: [0.04, 0.04, 0.04], mass: 0.08,
     rgba: [0.95, 0.50, 0.70, 1], region: objects_area}

perturbations:
  - name: snatch
    trigger: {type: target_grasped}
    effect: {type: take_from_gripper, region: snatch_area}
