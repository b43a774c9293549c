name: expert_planted
controllers:
  - {label: expert, controller: expert, set: [max_grasp_width_m=0.042, transit_velocity_scale=0.2]}
settings: [ss_seen, dpp_seen]
episodes: 20
first_episode: 0
shards: 2
traces: false
