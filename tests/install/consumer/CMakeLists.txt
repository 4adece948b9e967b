# A project outside grainbridge that uses an installed grainbridge through its CMake package:
#   cmake -S tests/install/consumer -B BUILD -DCMAKE_PREFIX_PATH=<grainbridge install prefix>
#   cmake --build BUILD && BUILD/grainbridge_consumer
# (tests/install/check_install.sh does this after installing a fresh build of grainbridge).
cmake_minimum_required(VERSION 3.18)
project(grainbridge_consumer LANGUAGES CXX)
# Debian's Kokkos (found through Trilinos) supports no GNU extensions: it would warn and force this.
set(CMAKE_CXX_EXTENSIONS OFF)

find_package(grainbridge 0.1 REQUIRED)

add_executable(grainbridge_consumer main.cpp)
target_link_libraries(grainbridge_consumer PRIVATE grainbridge::dem)
