gb_add_unit_test(NAME coupling_ghost_interpolation_test SOURCES GhostParticleInterpolationTest.cpp
  DEPENDS grainbridge::coupling MPI_RANKS 1 2)
gb_add_unit_test(NAME coupling_projection_test SOURCES BridgingScaleProjectionTest.cpp
  DEPENDS grainbridge::coupling MPI_RANKS 1 2)
gb_add_unit_test(NAME coupling_fine_scale_damping_test SOURCES FineScaleDampingTest.cpp
  DEPENDS grainbridge::coupling MPI_RANKS 1 2)
gb_add_unit_test(NAME coupling_regions_test SOURCES OverlapRegionsTest.cpp DEPENDS grainbridge::coupling)
gb_add_unit_test(NAME coupling_energy_partition_test SOURCES EnergyPartitionTest.cpp DEPENDS grainbridge::coupling)
gb_add_unit_test(NAME coupling_calibration_test SOURCES ContinuumCalibrationTest.cpp
  DEPENDS grainbridge::coupling MPI_RANKS 1 2)
gb_add_unit_test(NAME coupling_model_test SOURCES CoupledModelTest.cpp
  DEPENDS grainbridge::coupling MPI_RANKS 1 2)
# Continuum Side = Left against the mirror image of the seed's layout (direct solves: one rank).
gb_add_unit_test(NAME coupling_mirrored_layout_test SOURCES MirroredLayoutTest.cpp
  DEPENDS grainbridge::coupling grainbridge::solvers)
gb_add_unit_test(NAME coupling_patch_test SOURCES GhostForcePatchTest.cpp DEPENDS grainbridge::coupling)
gb_add_unit_test(NAME coupling_reference_test SOURCES FullDEReferenceTest.cpp
  DEPENDS grainbridge::coupling grainbridge::solvers)
# LONG_CASES (cmake/GrainbridgeHelpers.cmake): long-run stability and convergence sweeps, left
# out of the sanitizer pass, where the other cases run the same code.
gb_add_unit_test(NAME coupling_partitioned_test SOURCES PartitionedCouplingTest.cpp
  DEPENDS grainbridge::coupling grainbridge::solvers MPI_RANKS 1 2
  LONG_CASES PartitionedCoupling.TransverseSceneAgreesWithTheMonolithicSolutionToItsReproducibility)
target_compile_definitions(coupling_partitioned_test PRIVATE GB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Label extended (CI leaves it out, tests/driver/CMakeLists.txt): the 2-rank run of the long case;
# CI runs it on 1 rank and the other cases on 2.
set_property(TEST coupling_partitioned_test_long_np2 APPEND PROPERTY LABELS extended)
gb_add_unit_test(NAME coupling_dispersion_test SOURCES DispersionTest.cpp
  DEPENDS grainbridge::coupling grainbridge::solvers MPI_RANKS 1 2)
gb_add_unit_test(NAME coupling_module_registry_test SOURCES ModuleRegistryTest.cpp
  DEPENDS grainbridge::coupling grainbridge::io MPI_RANKS 1 2)
gb_add_unit_test(NAME coupling_multi_time_step_test SOURCES MultiTimeStepTest.cpp
  DEPENDS grainbridge::coupling grainbridge::solvers MPI_RANKS 1 2
  LONG_CASES MultiTimeStep.TenToOneStaysStableOverAHundredThousandParticleSteps
             MultiTimeStep.ConvergesAtItsOrder)
target_compile_definitions(coupling_multi_time_step_test PRIVATE GB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gb_set_test_environment()
# Issue 15: the DE window grown by whole elements (state, energy, a continued run).
gb_add_unit_test(NAME coupling_window_refinement_test SOURCES WindowRefinementTest.cpp
  DEPENDS grainbridge::coupling grainbridge::solvers MPI_RANKS 1 2)
target_compile_definitions(coupling_window_refinement_test PRIVATE GB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gb_add_unit_test(NAME coupling_window_growth_rule_test SOURCES WindowGrowthRuleTest.cpp
  DEPENDS grainbridge::coupling MPI_RANKS 1 2)
target_compile_definitions(coupling_window_growth_rule_test PRIVATE GB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gb_add_unit_test(NAME coupling_adaptive_window_test SOURCES AdaptiveWindowTest.cpp
  DEPENDS grainbridge::coupling MPI_RANKS 1 2)
