# Scale balancing, human videos (data collection, not a Table I setting): frog piles of 2 to 6
# (dsb_seen: 3 to 5), so the human data balances loads the robot demos never see. Every key:
# docs/scenarios.md.
family: dsb
setting: human
scene: scenarios/scenes/default.yaml   # robot, table, physics (its objects are not used)
time_limit_s: 120
success_hold_s: 1.0
cameras:                               # 128x128; the third-person camera framed for this family
  width: 128                           # (from the robot's left, over the scale; docs/cameras.md)
  height: 128
  rig:
    - {name: third_person, pose: {position: [0.382, 0.460, 0.800], look_at: [0.511, 0.125, 0.164]}}
seeds: {base: 9000}                    # episode i: seed 9000 + i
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
     count: [2, 6], yaw: 0, rgba: [0.30, 0.75, 0.25, 1], region: left_pan}
  - {name: brown_weight, label: brown weight, shape: box, size: [0.04, 0.04, 0.04],
     mass: [0.03, 0.05], rgba: [0.50, 0.32, 0.18, 1], friction: 0.8, region: weights_area}
  - {name: blue_weight, label: blue weight, shape: box, size: [0.04, 0.04, 0.04],
     mass: [0.05, 0.08], rgba: [0.15, 0.30, 0.85, 1], friction: 0.8, region: weights_area}
  - {name: red_weight, label: red weight, shape: box, size: [0.04, 0.04, 0.04],
     mass: [0.08, 0.12], rgba: [0.85, 0.12, 0.12, 1], friction: 0.8, region: weights_area}
