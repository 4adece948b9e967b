add_subdirectory(grainbridge)
# The benchmarks are a performance tool that needs Google Benchmark; they are built with the tests
# (BUILD_TESTING, default ON), which run bench_cost_growth as a smoke test.
if(BUILD_TESTING)
  add_subdirectory(bench)
endif()
