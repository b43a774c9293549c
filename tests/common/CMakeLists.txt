add_subdirectory(config)
add_subdirectory(relations)
add_subdirectory(vision)
