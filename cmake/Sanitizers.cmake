# Sanitizers
# ----------
# GRAINBRIDGE_SANITIZE=ON builds grainbridge's own targets (packages, driver, tests; no benchmarks)
# with AddressSanitizer and UndefinedBehaviorSanitizer:
#   -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
# on compile and link. The options are directory-scoped (add_compile_options/add_link_options in
# the top directory, included before add_subdirectory), so they reach every target we define and
# nothing else: the imported Trilinos, Open MPI, LAPACK, Boost and GoogleTest targets are prebuilt
# Debian libraries and are not recompiled; they run uninstrumented against the ASan runtime.
# Use it with an optimised build that keeps debug info (tools/dev sanitize: RelWithDebInfo with
# -O1 -g into build-asan); runtime options and suppressions are in tools/sanitizers/ and
# docs/verification.md, section "Sanitizers".
option(GRAINBRIDGE_SANITIZE "Build grainbridge's own targets with AddressSanitizer + UBSan" OFF)

if(GRAINBRIDGE_SANITIZE)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    message(FATAL_ERROR "GRAINBRIDGE_SANITIZE needs GCC or Clang (found ${CMAKE_CXX_COMPILER_ID})")
  endif()
  set(GB_SANITIZE_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer
                        -fno-sanitize-recover=undefined)
  add_compile_options(${GB_SANITIZE_FLAGS})
  add_link_options(${GB_SANITIZE_FLAGS})
  if(CMAKE_BUILD_TYPE STREQUAL "Release")
    message(WARNING "GRAINBRIDGE_SANITIZE with CMAKE_BUILD_TYPE=Release: no debug info in the "
                    "reports; use RelWithDebInfo (tools/dev sanitize)")
  endif()
  # Unity build (CMake's default batches of 8 sources per target): the package libraries'
  # sources share their Trilinos headers and template instantiations, which dominate each
  # compile; the coupling library compiled in 53 s CPU in one unity unit against 187 s as 17
  # units (docs/performance.md, "Test suite and CI"). Only here: the Release build, which CI
  # runs first and the benchmarks measure, keeps one unit per source, so every source still
  # compiles on its own and a name can never bind to another file's internal one there.
  # GRAINBRIDGE_SANITIZE_UNITY_BUILD=OFF turns it off.
  option(GRAINBRIDGE_SANITIZE_UNITY_BUILD "Unity build of the sanitizer build" ON)
  if(GRAINBRIDGE_SANITIZE_UNITY_BUILD)
    set(CMAKE_UNITY_BUILD ON)
  endif()
  message(STATUS "grainbridge: sanitizers ON (${GB_SANITIZE_FLAGS}), build type ${CMAKE_BUILD_TYPE}, "
                 "unity build ${GRAINBRIDGE_SANITIZE_UNITY_BUILD}")
endif()
