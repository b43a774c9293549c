tts_library(tts_eval
  SRCS sweep.cc
  DEPS tts_episode tts_process tts_controllers)
