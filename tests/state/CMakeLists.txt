# History variables of cells (issue 12, item 2): CellState, the history interface of CellKernel
# and its use by MechanicsModelEvaluator, with a plastic test law (PlasticSpringKernel.hpp).
gb_add_unit_test(NAME state_cell_state_test SOURCES CellStateTest.cpp DEPENDS grainbridge::core)
gb_add_unit_test(NAME state_history_model_test SOURCES HistoryModelTest.cpp DEPENDS grainbridge::core
  MPI_RANKS 1 2)
gb_add_unit_test(NAME state_stateless_kernel_test SOURCES StatelessKernelTest.cpp DEPENDS grainbridge::dem
  MPI_RANKS 1 2)
# ChainFixtures.hpp (DE chain scene lists)
target_include_directories(state_stateless_kernel_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/dem)
gb_add_unit_test(NAME state_weighted_history_test SOURCES WeightedHistoryTest.cpp
  DEPENDS grainbridge::coupling grainbridge::dem)
target_include_directories(state_weighted_history_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/dem)
gb_set_test_environment()
