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
  files: [data/dsb_robot.h5, data/dsb_human.h5, data/ss_robot.h5, data/ss_human.h5,
          data/dpp_robot.h5, data/dpp_human.h5]
  stride: 3
  validation_demos: 1
training:
  epochs: 8
  batch_size: 32
  learning_rate: 0.0005
  weight_decay: 0.0001
  seed: 1
  threads: 1
  checkpoint_every: 50
  log_every: 10
