tts_test(sweep_test SRCS sweep_test.cc DEPS tts_metrics tts_config)
target_compile_definitions(sweep_test PRIVATE TTS_BINARY="$<TARGET_FILE:tts>")
add_dependencies(sweep_test tts)
