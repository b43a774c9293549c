name: expert_seeds_20_39
controllers:
  - {label: expert, controller: expert}
settings: [ss_seen, dpp_seen]
episodes: 20
first_episode: 20
shards: 2
traces: false
