add_subdirectory(robots)
add_subdirectory(harness)
add_subdirectory(metrics)
