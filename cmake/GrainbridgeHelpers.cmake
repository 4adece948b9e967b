# Environment of every test that starts MPI ranks: Open MPI may run as root (the CI container),
# and a rank that waits for a message yields its core instead of polling (mpi_yield_when_idle;
# Open MPI turns it on by itself only when it sees more ranks than slots, not when ctest -j 2
# runs an np2 test beside other tests). docs/performance.md, "Test suite and CI".
set(GB_MPI_TEST_ENVIRONMENT
  "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_mpi_yield_when_idle=1")

# gb_set_test_environment()
#   Called at the end of every tests/ directory: every test of the directory gets
#   GB_MPI_TEST_ENVIRONMENT (one-rank processes start MPI too, as singletons). Not
#   OMPI_MCA_ess_singleton_isolated=1, although it saves the 0.45 s a singleton spends starting its
#   orted: every isolated singleton takes the job name [[0,1],0] and so the same session directory,
#   and concurrent tests then fail in orte_init ("session_dir.c ... No such file or directory"; 1 of
#   96 tests under ctest -j 6, three single failures in full runs). docs/performance.md, "Test
#   suite and CI".
macro(gb_set_test_environment)
  get_property(_gb_tests DIRECTORY PROPERTY TESTS)
  if(_gb_tests)
    set_property(TEST ${_gb_tests} APPEND PROPERTY ENVIRONMENT ${GB_MPI_TEST_ENVIRONMENT})
  endif()
endmacro()

# gb_add_package(NAME <name> DEPENDS <...>)
#   One library target per package: packages/<name>/{include,src}, built from every src/*.cpp
#   (so a new bond law, stepper or strategy is one new file plus its registration line, with
#   no source list to edit; CONFIGURE_DEPENDS re-globs when a file is added). Target grainbridge_<name>,
#   alias grainbridge::<name>, exported under the same name (EXPORT_NAME <name>, namespace
#   grainbridge::) by cmake/GrainbridgeInstall.cmake, which installs every target listed in the
#   global property GRAINBRIDGE_PACKAGES and its include/ tree. Our own code is compiled with
#   -Wall -Wextra; C++17 is part of the usage requirements (the headers need it).
function(gb_add_package)
  cmake_parse_arguments(GB "" "NAME" "DEPENDS" ${ARGN})
  file(GLOB GB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
  add_library(grainbridge_${GB_NAME} ${GB_SOURCES})
  add_library(grainbridge::${GB_NAME} ALIAS grainbridge_${GB_NAME})
  set_target_properties(grainbridge_${GB_NAME} PROPERTIES EXPORT_NAME ${GB_NAME})
  set_property(GLOBAL APPEND PROPERTY GRAINBRIDGE_PACKAGES ${GB_NAME})
  target_include_directories(grainbridge_${GB_NAME} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(grainbridge_${GB_NAME} PUBLIC cxx_std_17)
  target_link_libraries(grainbridge_${GB_NAME} PUBLIC ${GB_DEPENDS})
  # -Wno-stringop-overflow: GCC 12 false positive inside Piro/Teuchos templates (Piro_RythmosSolver_Def.hpp)
  # instantiated in our translation units; it is not about our code.
  target_compile_options(grainbridge_${GB_NAME} PRIVATE -Wall -Wextra -Wno-stringop-overflow)
endfunction()

# gb_add_unit_test(NAME <name> SOURCES <...> DEPENDS <...> [MPI_RANKS <n>...] [LABELS <...>]
#                  [LONG_CASES <gtest pattern>...])
#   A GoogleTest executable registered with ctest once per entry of MPI_RANKS (default 1);
#   entries > 1 run under mpiexec and are named <name>_np<n>.
#   LONG_CASES: GoogleTest patterns (Suite.Case, * allowed) of the cases that repeat the same
#   code over many steps (long-run stability, convergence sweeps). They run as a separate test
#   <name>_long[_np<n>] labelled long (so the Release suite runs them and the sanitizer pass,
#   which leaves out `long`, does not: docs/verification.md, "Sanitizers"); <name>[_np<n>] runs
#   every other case. A pattern that matches no case fails the _long test ("0 tests"), so a
#   renamed case cannot drop out unnoticed.
function(gb_add_unit_test)
  cmake_parse_arguments(GB "" "NAME" "SOURCES;DEPENDS;LABELS;MPI_RANKS;LONG_CASES" ${ARGN})
  add_executable(${GB_NAME} ${GB_SOURCES})
  target_link_libraries(${GB_NAME} PRIVATE ${GB_DEPENDS} grainbridge_test_main)
  target_compile_options(${GB_NAME} PRIVATE -Wall -Wextra -Wno-stringop-overflow)
  # Under the sanitizers the test's own translation units are compiled without optimisation: they
  # are the heaviest compiles (GoogleTest, every Trilinos template a test touches) and -O0 halves
  # them (SolverTest.cpp 43 s against 22 s CPU), while the code under test, the package libraries
  # and the driver, keeps -O1. Both are instrumented alike.
  if(GRAINBRIDGE_SANITIZE)
    target_compile_options(${GB_NAME} PRIVATE -O0)
  endif()
  # A test is one source (or a few unrelated ones): a unity build (the sanitizer build's) gains
  # nothing there, and a source included into a unity unit counts as a header for GCC's
  # -Wsubobject-linkage (fixtures in anonymous namespaces).
  set_target_properties(${GB_NAME} PROPERTIES UNITY_BUILD OFF)
  set_target_properties(${GB_NAME} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tests")
  if(NOT GB_MPI_RANKS)
    set(GB_MPI_RANKS 1)
  endif()
  # One ctest entry per (rank count, part): part "all" runs every case ("short": all but the
  # long ones), part "long" only those.
  set(parts all)
  if(GB_LONG_CASES)
    list(JOIN GB_LONG_CASES ":" long_filter)
    set(parts short long)
  endif()
  foreach(np IN LISTS GB_MPI_RANKS)
    set(launcher "")
    if(NOT np EQUAL 1)
      set(launcher ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} --oversubscribe)
    endif()
    foreach(part IN LISTS parts)
      set(filter "")
      set(suffix "")
      set(labels ${GB_LABELS})
      if(part STREQUAL "short")
        set(filter "--gtest_filter=-${long_filter}")
      elseif(part STREQUAL "long")
        set(filter "--gtest_filter=${long_filter}")
        set(suffix _long)
        list(APPEND labels long)
      endif()
      set(test_name ${GB_NAME}${suffix})
      if(NOT np EQUAL 1)
        set(test_name ${test_name}_np${np})
      endif()
      add_test(NAME ${test_name} COMMAND ${launcher} $<TARGET_FILE:${GB_NAME}> ${filter})
      set_tests_properties(${test_name} PROPERTIES PROCESSORS ${np} LABELS "${labels}"
        ENVIRONMENT "${GB_MPI_TEST_ENVIRONMENT}")
      if(part STREQUAL "long")
        set_tests_properties(${test_name} PROPERTIES FAIL_REGULAR_EXPRESSION "PASSED  \\] 0 tests")
      endif()
    endforeach()
  endforeach()
endfunction()
