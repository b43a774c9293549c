# TTS's task planner with the privileged oracle skill executor (issue 11 item 8;
# controllers/tts/oracle/planner_oracle_controller.h). These are the defaults: a test keeps the
# two equal. Override single keys on the command line, e.g.
#   tts eval --controller tts_planner_oracle --set variant=no_graph --set settle_s=4
# Paths are relative to the data root (the source tree, or $TTS_DATA_DIR). Unknown keys are refused.

variant: full                  # full | no_graph (Table III: no temporal graph) | timer (no relation predictor)
relation_mode: cascade         # only_ltp | cascade (LTP flags, the verifier confirms) | only_verifier (Table II)
checkpoint: controllers/checkpoints/ltp_trial.pt      # the LTP of the scale trials (ltp_trial.yaml; tts.yaml keeps ltp.pt)
verifier_checkpoint: controllers/checkpoints/verifier_trial.pt   # the learned verifier of the scale trials (cascade, only_verifier)
graphs:                        # temporal graphs from the human videos (controllers/checkpoints/README.md, "Temporal graphs")
  dsb: controllers/checkpoints/graphs/trial/dsb_human_perceived.json
  ss: controllers/checkpoints/graphs/trial/ss_human_perceived.json
  dpp: controllers/checkpoints/graphs/trial/dpp_human_perceived.json
check_every_steps: 5           # a relation check every 5 control steps (3 per second at 15 Hz)
flag_window: 2                 # checks the LTP's windowed argmax needs to accept a change (only_ltp)
cascade_flag_window: 1         # the same in cascade mode (the verifier filters false flags)
cascade_reject_backoff_checks: 3   # cascade: a change the verifier rejected is not asked again for 3 checks (1 s)
lookahead: 3                   # graph steps through nodes the planner does not issue (over, scale states)
settle_s: 3.0                  # balancing: the scale state must stay this long before a decision
timer_s: 15.0                  # variant timer: seconds per subgoal
placed_after_release: false    # a placement (x on/in y) counts, and the goal holds, only once the hand is open
open_hand_m: 0.07              # ... open: the measured opening above this (m)
guard_confirm_checks: 1        # a guard is violated once this many checks in a row perceive its pair otherwise
torch_threads: 1
perception:                    # the stand-in's degradations (none by default), drawn from the episode seed
  mask_grow_px: 0
  miss_probability: 0
  swap_probability: 0
  min_pixels: 1
expert: {}                     # the oracle skills' motions: the expert's settings (controllers/configs/expert.yaml)
