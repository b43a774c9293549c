cmake_minimum_required(VERSION 3.25)
project(tts_harness VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TTS_BUILD_TESTS "Build the GoogleTest suites" ON)
option(TTS_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(TtsWarnings)
include(TtsSanitizers)
include(TtsDependencies)
include(TtsHelpers)

# Where the data files (URDFs, configs, scenes) live; compiled in as the default so that
# the tts binary finds them from any working directory. TTS_DATA_DIR overrides at run time.
set(TTS_SOURCE_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR})

add_subdirectory(common)
add_subdirectory(robots)
add_subdirectory(metrics)
add_subdirectory(controllers)
add_subdirectory(harness)
add_subdirectory(scenarios)

if(TTS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TTS_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(TTS_FUZZ)
  add_subdirectory(fuzz)
endif()
