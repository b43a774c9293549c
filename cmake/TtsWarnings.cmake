# Warnings, set once for every target of the project (tts_library / tts_test / tts_binary).
# -Wshadow=local is GCC's spelling; clang (the fuzz and sanitizer builds) has none like it.
set(TTS_WARNINGS -Wall -Wextra -Wpedantic $<$<CXX_COMPILER_ID:GNU>:-Wshadow=local> -Wnon-virtual-dtor)
