# TTS in the loop (issue 13; controllers/tts/tts_controller.h): the planning side (perception
# stand-in, relation predictor, temporal graph, generator, guards), the Track Predictor and
# the Action Policy. These are the defaults: a test keeps the two equal. Override single keys on
# the command line, e.g.
#   tts eval --controller tts --set relation_mode=only_ltp --set ensemble=false
# Paths are relative to the data root (the source tree, or $TTS_DATA_DIR). Unknown keys are refused.

variant: full                  # full | no_graph (Table III: no temporal graph) | timer (no relation predictor)
relation_mode: cascade         # only_ltp | cascade (LTP flags, the verifier confirms) | only_verifier (Table II)
checkpoint: controllers/checkpoints/ltp.pt            # the LTP
verifier_checkpoint: controllers/checkpoints/verifier.pt   # the learned verifier (cascade, only_verifier)
graphs:                        # temporal graphs from the human videos (controllers/checkpoints/README.md, "Temporal graphs")
  dsb: controllers/checkpoints/graphs/dsb_human_perceived.json
  ss: controllers/checkpoints/graphs/ss_human_perceived.json
  dpp: controllers/checkpoints/graphs/dpp_human_perceived.json
check_every_steps: 5           # a relation check every 5 control steps (3 per second at 15 Hz)
flag_window: 2                 # checks the LTP's windowed argmax needs to accept a change (only_ltp)
cascade_flag_window: 1         # the same in cascade mode (the verifier filters false flags)
cascade_reject_backoff_checks: 3   # cascade: a change the verifier rejected is not asked again for 3 checks (1 s)
lookahead: 3                   # graph steps through nodes the planner does not issue (over, scale states)
settle_s: 3.0                  # balancing: the scale state must stay this long before a decision
timer_s: 15.0                  # variant timer: seconds per subgoal
placed_after_release: true     # a placement (x on/in y) counts, and the goal holds, only once the hand is open
open_hand_m: 0.07              # ... open: the measured opening above this (m)
guard_confirm_checks: 6        # a guard is violated once this many checks in a row perceive its pair otherwise
torch_threads: 1               # LibTorch threads (one per eval worker)
perception:                    # the stand-in's degradations (none by default), drawn from the episode seed
  mask_grow_px: 0
  miss_probability: 0
  swap_probability: 0
  min_pixels: 1
policy_checkpoint: controllers/checkpoints/policy_anchored.pt   # the Action Policy (its config names its output and track prior; policy.pt: the chunk variant v5)
track_checkpoint: controllers/checkpoints/track.pt     # the Track Predictor (the track prior)
ensemble: true                 # temporal ensembling of the overlapping action chunks
ensemble_m: 0.1                # chunk weights exp(-m i), i = 0 the oldest prediction
waypoint_speed_mps: 0.15       # a waypoint policy (output: waypoint): the TCP's speed towards the waypoint
waypoint_gate_m: 0.015         # ... how near the waypoint the TCP must be for the gripper to change
waypoint_smoothing: 1.0        # ... the newest waypoint's weight in an average over steps (1: newest only)
waypoint_lead_m: 0.0           # ... the path stepped from the last commanded position, at most this ahead of the TCP (0: from the TCP)
waypoint_top_down: true        # ... only the waypoint rotation's yaw, the gripper pointing down
stall_s: 4.0                   # ... the TCP within stall_radius_m this long: back to the start pose (0: never)
stall_radius_m: 0.01
latch_tcp_waypoints: true      # output: anchored: a waypoint against the TCP held until reached, not re-taken each step
grasp_below_top_m: 0.02        # ... a grasp against x no higher than this below x's perceived top (0: off)
grasp_close_below_m: 0.05      # ... against x with the hand open, a predicted opening below this is a grasp (the follower's elsewhere: 0.04)
release_open_above_m: 0.025    # ... against y holding x, a predicted opening above this is a release, made where the TCP is once over and no higher than the waypoint (0: off)
grip_at_anchors: true          # ... the gripper closes only against x, opens only against x or y (against the TCP: as it is)
phase_mask: true               # ... the anchors follow the hand's phase: the TCP only near the last gripper change, x unless holding, y while holding or just released
phase_near_m: 0.06             # ... near: within this (xy)
phase_empty_below_m: 0.005     # ... closed with the measured opening below this: holding nothing (the hand opens)
phase_one_tcp_waypoint: false  # ... the TCP for one waypoint after a gripper change only (tried: results/table1_tts_phase_once/)
phase_one_lift: true           # ... or only holding x: one waypoint after the grasp (the lift), then on to y
open_empty_here: true          # ... closed on nothing, the hand opens where it is (not at the next waypoint)
grasp_across_long_above: 0.4   # ... a grasp of an x elongated this much (0: a square, 1: a line) turned to close across its long side (0: off)
release_clear_m: 0.05          # ... holding x, a waypoint against y (an elongated top) moved along its long centre line away from what lies in y, up to this far (0: off)
y_remember_near_m: 0           # ... holding x, y's top as perceived from farther than this (xy), used when nearer (0: off; see tts_options.h)
approach_within_m: 0.02        # ... a waypoint against x (hand open) or y (holding) approached from above: farther than this (xy), rise first
approach_clear_m: 0.06         # ... to the anchor's perceived top + this, across at that height, then down (0 within_m: off)
look_again_s: 1.0              # the subgoal's y, or x while not held, perceived in neither view this long: back to the start pose until it is (0: never)
look_scan_m: 0.18              # ... then the start pose this far to the left and to the right in turn, each held look_again_s (0: the start pose only)
