# The scripted expert (privileged; controllers/expert/expert_options.h documents every key).
# These are the defaults: `--controller expert` without --config runs exactly this file, and a
# test keeps the two equal. Copy it to change settings, or override single keys on the command
# line: tts eval ... --controller expert --set hover_m=0.15 --set planner.max_iterations=5000
# Lengths in m, speeds in m/s, angles in rad, times in s. Unknown keys are refused.

control_rate_hz: 15.0
hover_m: 0.12                 # pre-grasp height above the grasp
descend_speed_mps: 0.15       # approach and lift
lower_speed_mps: 0.08         # lowering a held object onto its support
grasp_force_n: 40.0
transit_velocity_scale: 0.35  # of the joint velocity limits
transit_accel_scale: 0.3      # of the joint acceleration limits
transit_tcp_speed_mps: 0.6
linear_velocity_scale: 0.5
lost_distance_m: 0.06         # object centre this far from the TCP: not in the hand
max_consecutive_failures: 12  # planning/grasp failures in a row before giving up

# Gripper and grasp
open_width_m: 0.08
max_grasp_width_m: 0.075
grasp_opening_margin_m: 0.02
reopen_below_m: 0.005
reopen_above_m: 0.015
grasp_hold_s: 0.3
release_hold_s: 0.2
missed_grasp_fraction: 0.2
min_held_width_m: 0.003
release_margin_m: 0.03
moved_tolerance_m: 0.01
retry_delay_s: 0.5
place_hover_min_m: 0.10
place_hover_drop_m: 0.02
retreat_m: 0.10

# Transit: up, over (planned with OMPL), down
rise_speed_factor: 2.0
height_tolerance_m: 0.02
hover_raise_tries: 4
hover_raise_step_m: 0.04
start_free_rad: 0.05
densify_rad: 0.02
transit_tcp_accel_mps2: 1.5

# Straight Cartesian segments
linear_step_m: 0.005
linear_step_rad: 0.02
max_joint_jump_rad: 0.3
linear_accel_scale: 0.3
linear_tcp_accel_mps2: 0.5
segment_check_step_m: 0.01
segment_check_short_m: 0.02

planner:
  limit_margin_rad: 0.02
  check_resolution: 0.0015
  range_rad: 0.5
  max_iterations: 20000
  safety_time_limit_s: 20.0
  shortcut_steps: 200
  smoothing_steps: 3

human_style: false            # demonstrate like a person (the human-hand videos)
scale_trial_probability: 0.0  # balancing (tts collect --scale-trial): every weight into the pan first, the unneeded ones out once the scale settles
human_style_options:
  min_speed_scale: 0.6
  max_speed_scale: 1.3
  min_hover_m: 0.08
  max_hover_m: 0.18
  max_approach_offset_m: 0.05
  pause_probability: 0.35
  min_pause_s: 0.2
  max_pause_s: 1.0
  max_path_noise_m: 0.01
  noise_terms: 3
  min_noise_hz: 0.2
  max_noise_hz: 0.9
