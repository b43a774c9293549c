# Off-screen rendering through OSMesa (the camera maths is common/vision's).
tts_library(tts_render
  SRCS gl_api.cc osmesa_context.cc mesh.cc renderer.cc
  DEPS tts_vision Eigen3::Eigen
  PRIVATE_DEPS tts::osmesa)
