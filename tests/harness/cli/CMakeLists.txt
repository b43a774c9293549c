tts_test(tts_cli_test SRCS tts_cli_test.cc DEPS tts_config)
target_compile_definitions(tts_cli_test PRIVATE TTS_BINARY="$<TARGET_FILE:tts>")
add_dependencies(tts_cli_test tts)
