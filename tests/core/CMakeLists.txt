gb_add_unit_test(NAME core_test SOURCES CoreTest.cpp DEPENDS grainbridge::core MPI_RANKS 1 2)
