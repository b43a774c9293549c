# The Action Policy (controllers/tts/policy/policy_model.h), trained on the 30 robot demos of
# each family's seen setting (the paper's budget); subgoal labels of the demos without
# @annotated come from the trained relation predictor (data.labels: ltp).
# `tts train policy --config controllers/configs/policy.yaml --out out/policy`.
model: policy
network:
  image_px: 128
  width: 128
  layers: 2
  heads: 4
  feedforward: 256
  dropout: 0.1
  chunk: 8            # actions per prediction (15 Hz); the controller ensembles overlapping chunks
  track_prior: true
  track_points: 32    # the Track Predictor's points per view (16 on x, 16 on y)
  track_horizon: 16
  reference_frames: false # true: positions relative to the TCP, x or y (a soft choice per step)
  image_pool: mean        # a view's CNN map averaged (flatten: every position; memorises scenes)
augment:
  shift_px: 4
  proprio_noise: 0.01
data:
  # relative to --data-dir (default: data/ of the source tree, where scripts/collect.sh writes)
  files: [dart/dsb_robot.h5, dart/ss_robot.h5, dart/dpp_robot.h5]   # DART demos (scripts/collect.sh)
  stride: 2
  validation_demos: 2
  labels: ltp
  ltp_checkpoint: controllers/checkpoints/ltp.pt
  track_checkpoint: controllers/checkpoints/track.pt
training:
  epochs: 6
  batch_size: 32
  learning_rate: 0.0005
  weight_decay: 0.0001
  seed: 1
  threads: 2
  checkpoint_every: 100
  log_every: 20
