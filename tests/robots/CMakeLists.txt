tts_test(urdf_parser_test SRCS urdf_parser_test.cc DEPS tts_robot_description)

add_subdirectory(kinematics)
add_subdirectory(sim)
add_subdirectory(cameras)
add_subdirectory(safety)
if(TARGET tts_fci_emulator)
  add_subdirectory(franka)
endif()
