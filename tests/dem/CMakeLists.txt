gb_add_unit_test(NAME dem_bond_law_test SOURCES BondLawTest.cpp DEPENDS grainbridge::dem)
gb_add_unit_test(NAME dem_particle_chain_model_test SOURCES ParticleChainModelTest.cpp
  DEPENDS grainbridge::dem MPI_RANKS 1 2)
# Breakable bonds and frictional contact (issue 14, item 1): one bond through the kernel's
# history, and explicit chains through the Integrator (ModelTesting.hpp from tests/common).
gb_add_unit_test(NAME dem_breakable_bond_test SOURCES BreakableBondTest.cpp DEPENDS grainbridge::dem)
gb_add_unit_test(NAME dem_breaking_chain_test SOURCES BreakingChainTest.cpp DEPENDS grainbridge::solvers grainbridge::dem
  MPI_RANKS 1 2)
# The striking body (issue 14, item 3): Hertz impact and indenter closed forms, the critical
# step's contact bound, bad input.
gb_add_unit_test(NAME dem_striker_test SOURCES StrikerTest.cpp DEPENDS grainbridge::solvers grainbridge::dem)
# Heterogeneous chains (issue 14, item 2): distributions against closed forms, per-pair laws,
# the CSV reader, bad input, the weakest bond of a random chain on 1 and 2 ranks.
# LONG_CASES (cmake/GrainbridgeHelpers.cmake): the sampled moments of every distribution (a sweep
# of 1e5-sample runs), left out of the sanitizer pass, where the chains built from them still run.
gb_add_unit_test(NAME dem_heterogeneous_chain_test SOURCES HeterogeneousChainTest.cpp
  DEPENDS grainbridge::solvers grainbridge::dem MPI_RANKS 1 2
  LONG_CASES HeterogeneousChain.DistributionsHaveTheirClosedFormMomentsAndCdf)
# The fused explicit step (issue 16, point 3): the registered Central Difference stepper and the
# law-specific bond loop against the generic Thyra step and per-cell assembly, for every bond law,
# a breaking and a frictional chain, a striker; the blow-up message of the fused check.
gb_add_unit_test(NAME dem_fused_explicit_step_test SOURCES FusedExplicitStepTest.cpp
  DEPENDS grainbridge::solvers grainbridge::dem MPI_RANKS 1 2)
gb_set_test_environment()
