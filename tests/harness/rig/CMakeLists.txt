tts_test(sim_rig_test SRCS sim_rig_test.cc DEPS tts_rig)
tts_test(rig_framing_test SRCS framing_test.cc DEPS tts_rig)
