tts_library(tts_sensors
  SRCS camera_noise.cc sim_cameras.cc mask_extents.cc png_io.cc image_views.cc
  DEPS tts_world tts_render tts_camera_rig
  PRIVATE_DEPS tts::png)
