# libfranka always connects to port 1337: these tests hold one CTest resource lock, so they never
# run at the same time.
tts_test(fci_emulator_server_test SRCS fci_emulator_server_test.cc
  DEPS tts_fci_emulator tts_sim_backend tts_world Franka::Franka
  PROPERTIES RESOURCE_LOCK franka_port_1337)
tts_test(franka_backend_test SRCS franka_backend_test.cc
  DEPS tts_franka_backend tts_fci_emulator tts_sim_backend tts_world
  PROPERTIES RESOURCE_LOCK franka_port_1337)
