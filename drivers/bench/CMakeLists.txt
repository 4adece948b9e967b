# Google Benchmark of one explicit central-difference step of the DE chain: through the
# Thyra::ModelEvaluator and as a plain C++ loop. A performance tool, not a test: it is not
# registered with ctest. Run: build/bin/bench_dem_explicit_step --benchmark_min_time=0.2
add_executable(bench_dem_explicit_step BenchDemExplicitStep.cpp)
target_link_libraries(bench_dem_explicit_step PRIVATE
  grainbridge::dem grainbridge::solvers benchmark::benchmark)
target_compile_options(bench_dem_explicit_step PRIVATE -Wall -Wextra -Wno-stringop-overflow)

# Google Benchmark of the cost growth with N (issue 6): residual, explicit step and Newton linear
# solve of the DE chain, the micropolar beam and the coupled model at 1e3..1e6 dofs; the
# exponents are fitted by fit_exponent.py from --benchmark_format=json (docs/performance.md,
# "Cost growth"). Not a timing test: the ctest bench_cost_growth_smoke (tests/driver) only runs
# the smallest size once.
add_executable(bench_cost_growth BenchCostGrowth.cpp)
target_link_libraries(bench_cost_growth PRIVATE
  grainbridge::dem grainbridge::micropolar grainbridge::coupling grainbridge::solvers
  benchmark::benchmark)
target_compile_options(bench_cost_growth PRIVATE -Wall -Wextra -Wno-stringop-overflow)

# The cost of the outputs (issue 16, point 2): the same explicit chain solved bare, with the chain
# observer every 1000 steps and every step, interleaved (docs/performance.md, "Output cost"). Not
# a test; run through drivers/bench/output_cost.sh.
add_executable(bench_output_cost BenchOutputCost.cpp)
target_link_libraries(bench_output_cost PRIVATE grainbridge::dem grainbridge::io grainbridge::solvers)
target_compile_options(bench_output_cost PRIVATE -Wall -Wextra -Wno-stringop-overflow)
