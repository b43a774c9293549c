# The verifier of verifier.yaml trained on the balancing scale trials (docs/relation_predictor.md, "The left
# pan higher"): the dsb robot demos and human videos of data/trial/ (scripts/collect.sh collects
# them with `--scale-trial 1`: every weight in first, the scale tipped, the unneeded ones out).
# It reads the left pan higher, which the default one does not; `tts_planner_oracle` uses it.
# (With `mirror_pans: true` as well, the planner oracle's development split fell from 69 to 66
# of 70: mirrored frames blur which pan is which.) The `tts` controller keeps the default: with
# this one its policy, which never learned to take a weight out, did worse
# (docs/relation_predictor.md).
# `tts train verifier --config controllers/configs/verifier_trial.yaml --out out/verifier_trial`.
model: verifier
features:
  crop_px: 64       # the pair's union box per view
  margin: 0.2
network:
  channels: 16      # 16, 32, 64, 128 over four stride-2 convolutions
  hidden: 256
  dropout: 0.1
data:
  # relative to --data-dir (default: data/ of the source tree)
  files: [trial/dsb_robot.h5, trial/dsb_human.h5, ss_robot.h5, ss_human.h5, dpp_robot.h5, dpp_human.h5]
  stride: 6
  validation_demos: 1
  mirror_pans: false  # each training frame with a pan also mirrored: the pans' nouns swapped, lower <-> higher (harness/learn/pan_mirror.h)
training:
  epochs: 6
  batch_size: 64
  learning_rate: 0.001
  weight_decay: 0.0001
  seed: 1
  threads: 1
  checkpoint_every: 50
  log_every: 10
