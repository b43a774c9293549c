tts_test(inspect_transition_graph_test SRCS transition_graph_test.cc DEPS tts_inspect)
tts_test(inspect_dataset_info_test SRCS dataset_info_test.cc DEPS tts_inspect nlohmann_json::nlohmann_json)
tts_test(inspect_demo_video_test SRCS demo_video_test.cc DEPS tts_inspect opencv_core opencv_videoio)
# Runs the built tts binary on a synthetic file, as a user would.
tts_test(inspect_dataset_cli_test SRCS dataset_cli_test.cc DEPS tts_dataset)
target_compile_definitions(inspect_dataset_cli_test PRIVATE TTS_BINARY="$<TARGET_FILE:tts>")
add_dependencies(inspect_dataset_cli_test tts)
