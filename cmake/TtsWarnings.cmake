# Warnings, set once for every target of the project (tts_library / tts_test / tts_binary).
set(TTS_WARNINGS -Wall -Wextra -Wpedantic -Wshadow=local -Wnon-virtual-dtor)
