tts_library(tts_world
  SRCS physics_config.cc world.cc scene_config.cc collision_checker.cc
  DEPS tts_bullet_robot tts_config tts_camera_rig tts_scene_state)
