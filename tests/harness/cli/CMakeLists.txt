tts_test(tts_cli_test SRCS tts_cli_test.cc DEPS tts_config)
target_compile_definitions(tts_cli_test PRIVATE TTS_BINARY="$<TARGET_FILE:tts>")
add_dependencies(tts_cli_test tts)

if(TARGET tts_franka_backend)
  # libfranka always connects to port 1337 (a resource lock with tests/robots/franka).
  tts_test(franka_cli_test SRCS franka_cli_test.cc DEPS tts_config opencv_core opencv_videoio
    PROPERTIES RESOURCE_LOCK franka_port_1337)
  target_compile_definitions(franka_cli_test PRIVATE TTS_BINARY="$<TARGET_FILE:tts>")
  add_dependencies(franka_cli_test tts)
endif()

tts_test(cli_input_test SRCS cli_input_test.cc DEPS tts_config)
target_compile_definitions(cli_input_test PRIVATE TTS_BINARY="$<TARGET_FILE:tts>")
add_dependencies(cli_input_test tts)
