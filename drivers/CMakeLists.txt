add_subdirectory(grainbridge)
# The benchmarks are a performance tool that needs Google Benchmark; they are built with the tests
# (BUILD_TESTING, default ON), which run bench_cost_growth as a smoke test. Not in the sanitizer
# build: a benchmark measures the Release code, and what it runs the tests run too.
if(BUILD_TESTING AND NOT GRAINBRIDGE_SANITIZE)
  add_subdirectory(bench)
endif()
