add_subdirectory(expert)
add_subdirectory(tts)
add_subdirectory(scripted)
