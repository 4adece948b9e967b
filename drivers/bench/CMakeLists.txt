# Google Benchmark of one explicit central-difference step of the DE chain: through the
# Thyra::ModelEvaluator and as a plain C++ loop. A performance tool, not a test: it is not
# registered with ctest. Run: build/bin/bench_dem_explicit_step --benchmark_min_time=0.2
add_executable(bench_dem_explicit_step BenchDemExplicitStep.cpp)
target_link_libraries(bench_dem_explicit_step PRIVATE
  grainbridge::dem grainbridge::solvers benchmark::benchmark)
target_compile_options(bench_dem_explicit_step PRIVATE -Wall -Wextra -Wno-stringop-overflow)
