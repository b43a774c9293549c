# Sequential stacking, seen (Table I "SS Seen"): stack red, yellow, blue bottom to top.
# Every key: docs/scenarios.md. A fourth block: add it under objects and to the order.
family: ss
setting: seen
scene: scenarios/scenes/default.yaml
time_limit_s: 90
success_hold_s: 1.0
cameras:                               # 128x128; the third-person camera framed for this family
  width: 128                           # (in front, 43 degrees down, stacks seen from the side; docs/cameras.md)
  height: 128
  rig:
    - {name: third_person, pose: {position: [1.112, -0.129, 0.574], look_at: [0.618, -0.030, 0.099]}}
seeds: {base: 3000}
instruction: "stack the blocks from bottom to top: {order}"

regions:
  - {name: blocks_area, centre: [0.50, 0.0], size: [0.30, 0.50]}

stacking:
  orders:                          # one drawn per episode, bottom to top
    - [red_block, yellow_block, blue_block]

objects:
  - {name: red_block, label: red block, shape: box, size: [0.045, 0.045, 0.045], mass: 0.1,
     rgba: [0.85, 0.12, 0.12, 1], friction: 0.8, region: blocks_area}
  - {name: yellow_block, label: yellow block, shape: box, size: [0.045, 0.045, 0.045], mass: 0.1,
     rgba: [0.95, 0.80, 0.10, 1], friction: 0.8, region: blocks_area}
  - {name: blue_block, label: blue block, shape: box, size: [0.045, 0.045, 0.045], mass: 0.1,
     rgba: [0.15, 0.30, 0.85, 1], friction: 0.8, region: blocks_area}
