tts_test(config_text_file_test SRCS text_file_test.cc DEPS tts_config)
tts_test(config_yaml_config_test SRCS yaml_config_test.cc DEPS tts_config)
tts_test(fields_test SRCS fields_test.cc DEPS tts_config)
tts_test(config_rpy_test SRCS rpy_test.cc DEPS tts_config)
