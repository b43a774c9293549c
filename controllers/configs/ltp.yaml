# The LTP relation predictor (controllers/tts/relation/ltp_model.h): trained only on the
# @annotated demos (5 robot + 5 human per family); the last annotated demo of each file
# validates. `tts train ltp --config controllers/configs/ltp.yaml --out out/ltp`.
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
