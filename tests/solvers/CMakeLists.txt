gb_add_unit_test(NAME solvers_test SOURCES SolverTest.cpp
  DEPENDS grainbridge::dem grainbridge::solvers MPI_RANKS 1 2)
gb_add_unit_test(NAME solvers_partitioned_test SOURCES PartitionedSolverTest.cpp
  DEPENDS grainbridge::dem grainbridge::solvers MPI_RANKS 1 2)
gb_add_unit_test(NAME solvers_linear_solver_factory_test SOURCES LinearSolverFactoryTest.cpp
  DEPENDS grainbridge::solvers)
gb_add_unit_test(NAME solvers_stepper_order_test SOURCES StepperOrderTest.cpp
  DEPENDS grainbridge::solvers MPI_RANKS 1 2)
