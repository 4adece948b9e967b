# Finds every external dependency of grainbridge and fails with the Debian package to install.
# All of them come from Debian 12; `tools/dev install` installs them.

macro(gb_require found_var what debian_package)
  if(NOT ${found_var})
    message(FATAL_ERROR "grainbridge: ${what} not found. Install the Debian package "
                        "'${debian_package}' (or run: tools/dev install).")
  endif()
endmacro()

find_package(MPI COMPONENTS CXX QUIET)
gb_require(MPI_CXX_FOUND "MPI (C++ bindings)" "libopenmpi-dev")

set(GB_TRILINOS_COMPONENTS
  Teuchos Kokkos Tpetra Thyra ThyraTpetraAdapters Stratimikos Amesos2 Belos Ifpack2 Anasazi NOX Piro)
find_package(Trilinos 13.2 QUIET COMPONENTS ${GB_TRILINOS_COMPONENTS})
gb_require(Trilinos_FOUND "Trilinos 13.2 (${GB_TRILINOS_COMPONENTS})"
           "trilinos-all-dev libptscotch-dev libscotch-dev")

# LAPACK (Debian's reference LAPACK, which Trilinos links too): the banded Cholesky of the
# bridging-scale projection (dpbtrf/dpbtrs, not wrapped by Teuchos::LAPACK).
find_package(LAPACK QUIET)
gb_require(LAPACK_FOUND "LAPACK" "liblapack-dev")

# METIS (cmake/FindMETIS.cmake, libmetis-dev) is found by the graph partitioner that uses it, not before.

# Tests and benchmarks only (BUILD_TESTING, from include(CTest) before this file): GoogleTest,
# Google Benchmark and Boost (property_tree, in the VTK read-back of tests/io, which also finds
# VTK). The libraries and the grainbridge executable use none of them.
if(BUILD_TESTING)
  find_package(Boost 1.74 QUIET)
  gb_require(Boost_FOUND "Boost" "libboost-all-dev")

  find_package(GTest QUIET)
  gb_require(GTest_FOUND "GoogleTest" "libgtest-dev")

  find_package(benchmark QUIET)
  gb_require(benchmark_FOUND "Google Benchmark" "libbenchmark-dev")
endif()

# One interface target carrying Trilinos: its headers are SYSTEM so that -Wall -Wextra
# reports only our own code. It is installed and exported as grainbridge::trilinos
# (cmake/GrainbridgeInstall.cmake) with these same properties: absolute Debian paths
# (/usr/include/trilinos, ...) and Trilinos' own imported targets (trilinos_tpetra, ...), which
# grainbridgeConfig.cmake re-creates by finding Trilinos with the components above.
add_library(gb_trilinos INTERFACE)
target_include_directories(gb_trilinos SYSTEM INTERFACE ${Trilinos_INCLUDE_DIRS} ${Trilinos_TPL_INCLUDE_DIRS})
target_link_libraries(gb_trilinos INTERFACE ${Trilinos_LIBRARIES} ${Trilinos_TPL_LIBRARIES} MPI::MPI_CXX)
add_library(grainbridge::trilinos ALIAS gb_trilinos)
set_target_properties(gb_trilinos PROPERTIES EXPORT_NAME trilinos)

message(STATUS "grainbridge: Trilinos ${Trilinos_VERSION}, MPI ${MPI_CXX_VERSION}, tests and benchmarks "
               "${BUILD_TESTING}")
