tts_library(tts_world
  SRCS physics_config.cc world.cc
  DEPS tts_bullet_robot tts_config)
