# One-line declarations of the project's targets.
#
#   tts_library(NAME SRCS a.cc b.cc DEPS other_lib Eigen3::Eigen)
#   tts_test(NAME SRCS a_test.cc DEPS lib [PROPERTIES P V ...])  -> GoogleTest binary registered with CTest
#   tts_benchmark(NAME SRCS a_bench.cc DEPS lib)
#   tts_binary(NAME SRCS main.cc DEPS lib)
#   tts_interface_library(NAME DEPS lib)     -> headers only, no sources
#   tts_fuzzer(NAME SRCS a_fuzzer.cc DEPS lib) -> libFuzzer binary (only with -DTTS_FUZZ=ON)

function(_tts_common target)
  target_compile_options(${target} PRIVATE ${TTS_WARNINGS})
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR})
endfunction()

function(tts_library name)
  cmake_parse_arguments(ARG "" "" "SRCS;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(${name} STATIC ${ARG_SRCS})
  _tts_common(${name})
  target_link_libraries(${name} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
endfunction()

function(tts_test name)
  cmake_parse_arguments(ARG "" "" "SRCS;DEPS;PROPERTIES" ${ARGN})
  add_executable(${name} ${ARG_SRCS})
  _tts_common(${name})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} tts_config GTest::gtest GTest::gtest_main)
  include(GoogleTest)
  # Each build tree has its own temporary folder (gtest's TempDir()), so test runs of two
  # checkouts on one machine never share a fixed path under /tmp.
  file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/test_tmp)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "TTS_DATA_DIR=${TTS_SOURCE_DATA_DIR}"
                                  ENVIRONMENT_MODIFICATION "TEST_TMPDIR=set:${CMAKE_BINARY_DIR}/test_tmp"
                                  ${ARG_PROPERTIES})
endfunction()

function(tts_benchmark name)
  cmake_parse_arguments(ARG "" "" "SRCS;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SRCS})
  _tts_common(${name})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} tts_config benchmark::benchmark)
endfunction()

function(tts_binary name)
  cmake_parse_arguments(ARG "" "" "SRCS;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SRCS})
  _tts_common(${name})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
endfunction()

function(tts_interface_library name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  add_library(${name} INTERFACE)
  target_include_directories(${name} INTERFACE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} INTERFACE ${ARG_DEPS})
endfunction()

function(tts_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SRCS;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SRCS})
  _tts_common(${name})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()
