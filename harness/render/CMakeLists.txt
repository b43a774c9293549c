# Off-screen rendering through OSMesa. The camera maths is its own library without OpenGL,
# for code that only projects points.
tts_library(tts_camera_model
  SRCS camera_model.cc
  DEPS Eigen3::Eigen)

tts_library(tts_render
  SRCS gl_api.cc osmesa_context.cc mesh.cc renderer.cc
  DEPS tts_camera_model Eigen3::Eigen
  PRIVATE_DEPS tts::osmesa)
