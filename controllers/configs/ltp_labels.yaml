# The LTP that labels the Action Policy's robot demos (controllers/checkpoints/ltp_labels.pt;
# `data.ltp_checkpoint` of the policy configs): the relation predictor of before 2026-12-25,
# trained on the balancing data without scale trials and without mirrored pans. The monitor's LTP
# (ltp.yaml, ltp.pt) reads the scale better, but its labels agree less with the true subgoals on
# the DART demos (71.2% of frames against 77.9%), and a policy trained on them did worse in
# every family (docs/relation_predictor.md, "The left pan higher"). Reproduce: the dsb files
# collected with `DSB_SCALE_TRIAL=0` (scripts/collect.sh) into DIR, then
# `tts train ltp --config controllers/configs/ltp_labels.yaml --data-dir DIR --out out/ltp_labels`.
model: ltp
features:
  crop_px: 32       # masked crop per instance and view
  margin: 0.15
network:
  width: 128
  layers: 4
  heads: 4
  feedforward: 256
  dropout: 0.1
  cnn_channels: 32
data:
  # relative to --data-dir (default: data/ of the source tree, where scripts/collect.sh writes)
  files: [dsb_robot.h5, dsb_human.h5, ss_robot.h5, ss_human.h5, dpp_robot.h5, dpp_human.h5]
  stride: 3
  validation_demos: 1
  mirror_pans: false  # each training frame with a pan also mirrored: the pans' nouns swapped, lower <-> higher (harness/learn/pan_mirror.h)
training:
  epochs: 4
  batch_size: 32
  learning_rate: 0.0005
  weight_decay: 0.0001
  seed: 1
  threads: 1
  checkpoint_every: 50
  log_every: 10
