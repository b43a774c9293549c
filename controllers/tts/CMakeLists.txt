# TTS's learned stack. LibTorch is linked only by the model libraries (*_torch.cc); the rest
# (perception, features, flag logic, checkpoint metadata) builds without it.

tts_library(tts_learning_base
  SRCS learning/checkpoint_meta.cc learning/train_options.cc
  DEPS tts_config nlohmann_json::nlohmann_json)

tts_library(tts_learning_torch
  SRCS learning/train_loop_torch.cc
  DEPS tts_learning_base ${TORCH_LIBRARIES})

tts_library(tts_perception
  SRCS perception/perception_stand_in.cc
  DEPS tts_controller_api)

tts_library(tts_relation_base
  SRCS relation/ltp_input.cc relation/ltp_config.cc relation/change_flag.cc relation/relation_monitor.cc
  DEPS tts_perception tts_relations tts_learning_base)

tts_library(tts_ltp
  SRCS relation/ltp_torch.cc
  DEPS tts_relation_base tts_learning_torch)

tts_library(tts_track_base
  SRCS track/track_input.cc track/track_config.cc
  DEPS tts_config tts_relations tts_learning_base)

tts_library(tts_track
  SRCS track/track_torch.cc
  DEPS tts_track_base tts_learning_torch)
