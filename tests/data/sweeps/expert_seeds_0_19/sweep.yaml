name: expert_seeds_0_19
controllers:
  - {label: expert, controller: expert}
settings: [ss_seen, dpp_seen]
episodes: 20
first_episode: 0
shards: 2
traces: false
