tts_library(tts_demo
  SRCS pick_demo.cc
  DEPS tts_world tts_sim_backend)
