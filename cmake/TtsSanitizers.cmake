# Sanitizer builds (docs/fuzzing.md), each in a build directory of its own:
#   -DTTS_FUZZ=ON      clang only: the libFuzzer targets of fuzz/, everything instrumented for
#                      coverage and built with AddressSanitizer + UndefinedBehaviorSanitizer
#   -DTTS_SANITIZE=ON  the unit tests (any target) with ASan + UBSan, no fuzzer
# A sanitizer report aborts (no recovery), so a test or fuzz run fails on the first one.
option(TTS_FUZZ "Build the libFuzzer targets of fuzz/ (clang, ASan + UBSan)" OFF)
option(TTS_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)

if(TTS_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "TTS_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++-14 "
                      "-DCMAKE_C_COMPILER=clang-14 (scripts/fuzz.sh does)")
endif()
if(TTS_FUZZ OR TTS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()
if(TTS_FUZZ)
  # Coverage feedback from every project file; the fuzz executables add libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
