add_subdirectory(robots)
add_subdirectory(harness)
