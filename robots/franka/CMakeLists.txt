# Built only when libfranka and its research_interface headers are found (cmake/TtsDependencies.cmake).
# The FCI emulator's robot service: libfranka's wire protocol, no libfranka code linked.
tts_library(tts_fci_emulator
  SRCS fci_emulator_server.cc
  DEPS Eigen3::Eigen Threads::Threads tts_safety)
target_include_directories(tts_fci_emulator PRIVATE ${TTS_FRANKA_COMMON_INCLUDE_DIR})

# The franka backend: libfranka's control loop behind RobotBackend.
tts_library(tts_franka_backend
  SRCS franka_backend.cc
  DEPS tts_safety tts_kinematics Franka::Franka Threads::Threads)
