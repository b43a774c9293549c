tts_library(tts_rig
  SRCS sim_rig.cc framing.cc
  DEPS tts_world tts_sim_backend tts_sensors tts_scenarios)
