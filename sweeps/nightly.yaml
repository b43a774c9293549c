# The nightly sweep of the default controllers on the seven Table I settings.
# tts sweep plan sweeps/nightly.yaml; bash scripts/nightly.sh (docs/sweeps.md).
name: nightly
controllers:
  - label: expert
    controller: expert
    config: controllers/configs/expert.yaml
  - label: idle
    controller: idle
settings: [dsb_seen, dsb_perturbed, ss_seen, ss_unseen, dpp_seen, dpp_unseen, dpp_perturbed]
episodes: 20
shards: 4
reports: [markdown, csv, json]
slurm:
  time_limit: "02:00:00"
  cpus_per_task: 1
