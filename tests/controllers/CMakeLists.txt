add_subdirectory(expert)
