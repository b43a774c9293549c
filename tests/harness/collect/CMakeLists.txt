tts_test(relation_segments_test SRCS relation_segments_test.cc DEPS tts_collect)
tts_test(collection_test SRCS collection_test.cc DEPS tts_collect tts_scenarios)
target_compile_definitions(collection_test PRIVATE TTS_BINARY="$<TARGET_FILE:tts>")
add_dependencies(collection_test tts)
