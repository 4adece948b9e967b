cmake_minimum_required(VERSION 3.18)
project(grainbridge VERSION 0.1.0 DESCRIPTION "Concurrent DE / micropolar FE multiscale framework" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
# BUILD_TESTING (default ON) decides below whether the tests and the benchmarks (drivers/bench)
# are configured, and with them their dependencies (GoogleTest, Google Benchmark, Boost, VTK):
# with -DBUILD_TESTING=OFF only the libraries (packages/*) and the grainbridge executable are
# built, and those are not searched for.
include(CTest)
include(GNUInstallDirs)
include(GrainbridgeDependencies)
include(GrainbridgeHelpers)
include(Sanitizers)  # GRAINBRIDGE_SANITIZE=ON: ASan + UBSan on our targets (tools/dev sanitize)

# LLVM's lld links our ~60 executables (each against the static package libraries and ~150
# Trilinos shared libraries) in a fifth of GNU ld's time: 0.5 s CPU against 2.8 s for a test
# executable (docs/performance.md, "Test suite and CI"). The linker does not change the program.
option(GRAINBRIDGE_USE_LLD "Link with lld when the compiler accepts -fuse-ld=lld" ON)
if(GRAINBRIDGE_USE_LLD)
  include(CheckLinkerFlag)
  check_linker_flag(CXX "-fuse-ld=lld" GRAINBRIDGE_HAVE_LLD)
  if(GRAINBRIDGE_HAVE_LLD)
    add_link_options(-fuse-ld=lld)
  endif()
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")

add_subdirectory(packages)
add_subdirectory(drivers)

if(BUILD_TESTING)
  add_subdirectory(tests)
endif()

# cmake --install BUILD --prefix DIR: headers, libraries, bin/grainbridge and the CMake package
# grainbridge (find_package(grainbridge), targets grainbridge::<module>); docs/user-guide.md, section 8.
include(GrainbridgeInstall)
