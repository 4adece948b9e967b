# LONG_CASES (cmake/GrainbridgeHelpers.cmake): long-run stability and convergence sweeps, left
# out of the sanitizer pass, where the other cases run the same code.
gb_add_unit_test(NAME solvers_test SOURCES SolverTest.cpp
  DEPENDS grainbridge::dem grainbridge::solvers MPI_RANKS 1 2
  LONG_CASES CentralDifferenceSolver.StaysBoundedOver100000StepsAt099OfTheCriticalStep
             CentralDifferenceSolver.ConservesItsDiscreteEnergyOver10000Steps)
# Label extended (CI leaves them out, tests/driver/CMakeLists.txt): the 2-rank runs of the long
# cases; CI runs them on 1 rank and the other cases on 2.
set_property(TEST solvers_test_long_np2 APPEND PROPERTY LABELS extended)
gb_add_unit_test(NAME solvers_partitioned_test SOURCES PartitionedSolverTest.cpp
  DEPENDS grainbridge::dem grainbridge::solvers MPI_RANKS 1 2
  LONG_CASES PartitionedSolver.JacobiWithConstantRelaxationReachesTheMonolithicSolution)
gb_add_unit_test(NAME solvers_linear_solver_factory_test SOURCES LinearSolverFactoryTest.cpp
  DEPENDS grainbridge::solvers MPI_RANKS 1 2)
gb_add_unit_test(NAME solvers_generalized_alpha_spectrum_test SOURCES GeneralizedAlphaSpectrumTest.cpp
  DEPENDS grainbridge::solvers)
gb_add_unit_test(NAME solvers_stepper_order_test SOURCES StepperOrderTest.cpp
  DEPENDS grainbridge::solvers MPI_RANKS 1 2 LONG_CASES StepperOrder.EveryStepperHasItsTheoreticalOrder)
set_property(TEST solvers_stepper_order_test_long_np2 APPEND PROPERTY LABELS extended)
# Newton -> Print Iterations prints on rank 0 of the model's communicator (each rank its own
# one-rank model on 2 ranks); a hang would be a failure too.
gb_add_unit_test(NAME solvers_newton_print_ranks_test SOURCES NewtonPrintRanksTest.cpp
  DEPENDS grainbridge::dem grainbridge::solvers MPI_RANKS 1 2)
set_tests_properties(solvers_newton_print_ranks_test solvers_newton_print_ranks_test_np2 PROPERTIES TIMEOUT 120)

# Points that change role during a run (issue 12, item 3): withConditions, StateTransfer and the
# Integrator's layout hook, against runs that started with the final layout.
gb_add_unit_test(NAME solvers_layout_change_test SOURCES LayoutChangeTest.cpp
  DEPENDS grainbridge::dem grainbridge::solvers MPI_RANKS 1 2)
target_include_directories(solvers_layout_change_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/dem
  ${PROJECT_SOURCE_DIR}/tests/state)
# Points and cells added and removed during a run (issue 12, item 3): withTopology,
# TopologyTransfer (state by point id, history by cell id, new partitions) and the layout hook.
gb_add_unit_test(NAME solvers_topology_change_test SOURCES TopologyChangeTest.cpp
  DEPENDS grainbridge::dem grainbridge::solvers MPI_RANKS 1 2 3)
target_include_directories(solvers_topology_change_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/dem
  ${PROJECT_SOURCE_DIR}/tests/state)
gb_add_unit_test(NAME solvers_amesos2_distributed_test SOURCES Amesos2DistributedTest.cpp
  DEPENDS grainbridge::solvers MPI_RANKS 1 2)
# A lumped mass without W (issue 16, point 5) against the assembled W = M of the same model.
gb_add_unit_test(NAME solvers_mass_matrix_inverse_test SOURCES MassMatrixInverseTest.cpp
  DEPENDS grainbridge::solvers MPI_RANKS 1 2)
gb_set_test_environment()
