add_subdirectory(relations)
add_subdirectory(vision)
