add_subdirectory(grainbridge)
add_subdirectory(bench)
