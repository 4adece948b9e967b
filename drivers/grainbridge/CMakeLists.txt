add_executable(grainbridge main.cpp SceneRunner.cpp)
target_link_libraries(grainbridge PRIVATE grainbridge::coupling grainbridge::io grainbridge::solvers)
target_compile_options(grainbridge PRIVATE -Wall -Wextra -Wno-stringop-overflow)
