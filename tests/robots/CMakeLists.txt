tts_test(urdf_parser_test SRCS urdf_parser_test.cc DEPS tts_robot_description)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/kinematics/CMakeLists.txt)
  add_subdirectory(kinematics)
endif()
