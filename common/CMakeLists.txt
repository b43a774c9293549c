# The base libraries every part of the project may use: configuration files, triplets and the
# relation vocabulary, and the vision code that touches no simulator (camera projection, point
# seeds, point tracking).
add_subdirectory(config)
add_subdirectory(relations)
add_subdirectory(vision)
