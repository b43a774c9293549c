# The plain scene snapshot relations are computed from (the world produces it).
tts_interface_library(tts_scene_state
  DEPS tts_robot_description Eigen3::Eigen)
# Task scenarios as data: scenario files, episodes (Task), relations ground truth.
tts_library(tts_scenarios
  SRCS scenario_spec.cc scenario_summary.cc geometry.cc relations.cc placement.cc balance.cc open_box.cc task.cc
  DEPS tts_world tts_config tts_relations)
