add_subdirectory(render)
add_subdirectory(world)
add_subdirectory(sensors)
add_subdirectory(cli)
