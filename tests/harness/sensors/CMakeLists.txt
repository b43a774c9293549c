tts_test(sim_cameras_test SRCS sim_cameras_test.cc DEPS tts_rig)
