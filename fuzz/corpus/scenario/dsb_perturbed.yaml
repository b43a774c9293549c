# Dynamic scale balancing, perturbed (Table I "DSB Perturbed"): 2 frogs are added at 6 s
# (while the first weight is on its way, so the plan made at the start no longer balances),
# and 2 are taken away the moment the scale first balances (so it tips the other way and a
# weight usually has to come back out). Both always happen in an episode that succeeds: the
# tray has a slot for every frog count this can give, every such count is checked solvable
# when the episode is drawn, and success needs the goal to hold. Every key: docs/scenarios.md.
# Units: metres, kilograms, radians, seconds; world frame: robot base at the origin, table top
# z = 0, x forward, y to the robot's left. A frog pile lies in left_pan (+y); the robot is to
# balance it with weights in right_pan (-y).
family: dsb
setting: perturbed
scene: scenarios/scenes/default.yaml   # robot, table, physics (its objects are not used)
time_limit_s: 150
success_hold_s: 1.0
cameras:                               # 128x128; the third-person camera framed for this family
  width: 128                           # (from the robot's left, over the scale; docs/cameras.md)
  height: 128
  rig:
    - {name: third_person, pose: {position: [0.382, 0.460, 0.800], look_at: [0.511, 0.125, 0.164]}}
seeds: {base: 2000}                    # episode i: seed 2000 + i
instruction: "balance the scale by placing weights in the right tray"

regions:
  - {name: weights_area, centre: [0.36, 0.0], size: [0.12, 0.44]}

balance:
  position: [0.58, 0.0]       # pivot above this table point
  pivot_height: 0.20
  arm_length: 0.16            # pivot to tray centre
  tray_inner: [0.16, 0.08]    # across, along the beam
  tray_rim: 0.025
  beam_mass: 1.0
  com_below_pivot: 0.08
  angular_damping: 0.99
  level_tolerance: 0.05       # |hinge angle| <= 0.05 rad: (left_pan, level, right_pan)
  solvable_margin: 0.4        # some weights must balance the frogs within 0.4 * 0.05 rad
  frogs: frog
  weights: [brown_weight, blue_weight, red_weight]

objects:
  - {name: frog, label: toy frog, shape: box, size: [0.02, 0.02, 0.015], mass: [0.02, 0.03],
     count: [3, 4], yaw: 0, rgba: [0.30, 0.75, 0.25, 1], region: left_pan}
  - {name: brown_weight, label: brown weight, shape: box, size: [0.04, 0.04, 0.04],
     mass: [0.03, 0.05], rgba: [0.50, 0.32, 0.18, 1], friction: 0.8, region: weights_area}
  - {name: blue_weight, label: blue weight, shape: box, size: [0.04, 0.04, 0.04],
     mass: [0.05, 0.08], rgba: [0.15, 0.30, 0.85, 1], friction: 0.8, region: weights_area}
  - {name: red_weight, label: red weight, shape: box, size: [0.04, 0.04, 0.04],
     mass: [0.08, 0.12], rgba: [0.85, 0.12, 0.12, 1], friction: 0.8, region: weights_area}

perturbations:
  - name: more_frogs
    trigger: {type: time, time_s: 6}
    effect: {type: add_frogs, count: 2}
  - name: fewer_frogs
    trigger: {type: goal_holds}
    effect: {type: remove_frogs, count: 2}
