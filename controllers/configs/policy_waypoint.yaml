# The Action Policy with waypoint outputs (network.output: waypoint): per frame the pose and
# opening the demo heads for next, relative to the TCP, x or y; the tts controller moves towards
# it (controllers/tts/policy/waypoint_follower.h). Otherwise as policy.yaml.
# `tts train policy --config controllers/configs/policy_waypoint.yaml --out out/policy_waypoint`.
model: policy
network:
  image_px: 128
  width: 128
  layers: 2
  heads: 4
  feedforward: 256
  dropout: 0.1
  output: waypoint    # the pose and opening the demo heads for next (harness/learn/waypoint_labels.h)
  track_prior: true
  track_points: 32    # the Track Predictor's points per view (16 on x, 16 on y)
  track_horizon: 16
  reference_frames: true  # the waypoint relative to the TCP, x or y (a soft choice)
  image_pool: mean        # a view's CNN map averaged (flatten: every position; memorises scenes)
  object_estimates: true  # a token of where x's and y's tops are and how they are turned (perception/object_estimate.h)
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
  epochs: 5
  batch_size: 32
  learning_rate: 0.0005
  weight_decay: 0.0001
  seed: 1
  threads: 1          # as fast as 2 when anything else shares the cores (LibTorch's threads wait on each other)
  checkpoint_every: 100
  log_every: 20
