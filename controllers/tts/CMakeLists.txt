# TTS's learned stack. LibTorch is linked only by the model libraries (*_torch.cc); the rest
# (perception, features, flag logic, checkpoint metadata) builds without it.

tts_library(tts_learning_base
  SRCS learning/checkpoint_meta.cc learning/train_options.cc
  DEPS tts_config nlohmann_json::nlohmann_json)

tts_library(tts_learning_torch
  SRCS learning/train_loop_torch.cc
  DEPS tts_learning_base ${TORCH_LIBRARIES})

tts_library(tts_perception
  SRCS perception/perception_stand_in.cc perception/object_estimate.cc
  DEPS tts_controller_api tts_vision)

tts_library(tts_relation_base
  SRCS relation/ltp_input.cc relation/ltp_config.cc relation/change_flag.cc relation/relation_monitor.cc
       relation/verifier_input.cc relation/verifier_config.cc relation/verifier_monitors.cc
  DEPS tts_perception tts_relations tts_learning_base)

tts_library(tts_ltp
  SRCS relation/ltp_torch.cc
  DEPS tts_relation_base tts_learning_torch)

tts_library(tts_verifier
  SRCS relation/verifier_torch.cc
  DEPS tts_relation_base tts_learning_torch)

# The OpenAI-compatible chat client (libcurl), shared by the endpoint verifier and the planner.
tts_library(tts_endpoint
  SRCS endpoint/base64.cc endpoint/chat_client.cc
  DEPS nlohmann_json::nlohmann_json
  PRIVATE_DEPS CURL::libcurl tts_config)

tts_library(tts_endpoint_verifier
  SRCS relation/endpoint_verifier.cc
  DEPS tts_relation_base tts_endpoint tts_config
  PRIVATE_DEPS opencv_core opencv_imgcodecs)

# The task planner (no LibTorch: it sees relations through relation::RelationMonitor).
tts_library(tts_temporal_graph
  SRCS planner/temporal_graph.cc
  DEPS tts_relations nlohmann_json::nlohmann_json)

tts_library(tts_task_planner
  SRCS planner/instruction_grammar.cc planner/embedded_generator.cc planner/task_planner.cc
  DEPS tts_temporal_graph tts_relations)

# The planning side every TTS controller runs: perception, relation monitor, planner.
tts_library(tts_planning
  SRCS loop/planning_options.cc loop/planning_stack.cc
  DEPS tts_task_planner tts_ltp tts_verifier tts_perception tts_controller_api tts_config)

# The planner with the privileged oracle skill executor (the expert's motions).
tts_library(tts_planner_oracle
  SRCS oracle/planner_oracle_options.cc oracle/planner_oracle_controller.cc
  DEPS tts_planning tts_controller_expert tts_config)

tts_library(tts_track_base
  SRCS track/track_input.cc track/track_config.cc
  DEPS tts_config tts_relations tts_learning_base)

tts_library(tts_track
  SRCS track/track_torch.cc
  DEPS tts_track_base tts_learning_torch)

# The Action Policy: its input/config without LibTorch, the model with it.
tts_library(tts_policy_base
  SRCS policy/policy_input.cc policy/policy_config.cc policy/waypoint_follower.cc policy/waypoint_latch.cc
       policy/anchored_waypoint.cc policy/phase_mask.cc policy/approach.cc policy/look_timer.cc
       policy/release_spot.cc
  DEPS tts_relation_base tts_track_base tts_perception tts_vision tts_learning_base)

tts_library(tts_policy
  SRCS policy/policy_torch.cc
  DEPS tts_policy_base tts_learning_torch)

# `tts`: the planning side, the Track Predictor and the Action Policy in the loop.
tts_library(tts_controller_tts
  SRCS tts_options.cc tts_controller.cc
  DEPS tts_planning tts_track tts_policy tts_config)
