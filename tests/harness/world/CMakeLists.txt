tts_test(grasp_test SRCS grasp_test.cc DEPS tts_demo)
