# libfranka always connects to port 1337, so these cases share one GoogleTest process (a single
# TEST each would run as parallel CTest processes and collide on the port).
tts_test(fci_emulator_server_test SRCS fci_emulator_server_test.cc DEPS tts_fci_emulator tts_sim_backend tts_world Franka::Franka)
