# The language-conditioned ATM baseline: the Track Predictor with the instruction instead of the triplet
# trained on the point tracks of the robot demos and human videos of all three families.
# `tts train track --config controllers/configs/track_language.yaml --out out/track_language`.
model: track
network:
  image_px: 128
  patch_px: 16        # 8 x 8 image patch tokens
  width: 128
  layers: 2
  heads: 4
  feedforward: 256
  dropout: 0.0
  horizon: 16         # steps at 15 Hz
  max_points: 32      # per view: up to 16 per instance in the default data
  conditioning: language
  velocity_input: true  # the points' last-step motion in; displacement a residual on constant velocity
aux:
  patch_mask_ratio: 0.25
  reconstruction_weight: 0.1
  relation_weight: 0.1
augment:
  colour_jitter: 0.1
  shift_px: 3
data:
  # relative to --data-dir (default: data/ of the source tree, where scripts/collect.sh writes)
  files: [dsb_robot.h5, dsb_human.h5, ss_robot.h5, ss_human.h5, dpp_robot.h5, dpp_human.h5]
  stride: 24
  test_every: 5
  validation_demos: 1
  source: gt
training:
  epochs: 2
  batch_size: 32
  learning_rate: 0.0005
  weight_decay: 0.0001
  seed: 1
  threads: 1
  checkpoint_every: 50
  log_every: 10
