tts_test(sim_rig_test SRCS sim_rig_test.cc DEPS tts_rig)
