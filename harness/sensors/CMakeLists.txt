tts_library(tts_sensors
  SRCS camera_spec.cc sim_cameras.cc png_io.cc image_views.cc
  DEPS tts_world tts_render
  PRIVATE_DEPS tts::png)
