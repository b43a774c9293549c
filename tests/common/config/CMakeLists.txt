tts_test(fields_test SRCS fields_test.cc DEPS tts_config)
