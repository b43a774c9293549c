# Built only when libfranka and its research_interface headers are found (cmake/TtsDependencies.cmake).
tts_library(tts_fci_emulator
  SRCS fci_emulator_server.cc
  DEPS Eigen3::Eigen Threads::Threads)
target_include_directories(tts_fci_emulator PRIVATE ${TTS_FRANKA_COMMON_INCLUDE_DIR})
