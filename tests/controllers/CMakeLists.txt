add_subdirectory(expert)
add_subdirectory(tts)
