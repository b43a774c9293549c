# Controllers see camera frames, proprioception and the instruction, never the simulator: no
# library here links Bullet or the world.
tts_library(tts_controllers
  SRCS registry.cc idle/idle_controller.cc
  DEPS Eigen3::Eigen)
