# The learned verifier (controllers/tts/relation/verifier_model.h), the stand-in for the paper's
# LoRA-tuned InternVL2.5: trained only on the @annotated demos, like the LTP; the last
# annotated demo of each file validates.
# `tts train verifier --config controllers/configs/verifier.yaml --out out/verifier`.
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
  files: [dsb_robot.h5, dsb_human.h5, ss_robot.h5, ss_human.h5, dpp_robot.h5, dpp_human.h5]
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
