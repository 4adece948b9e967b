gb_add_unit_test(NAME dem_bond_law_test SOURCES BondLawTest.cpp DEPENDS grainbridge::dem)
gb_add_unit_test(NAME dem_particle_chain_model_test SOURCES ParticleChainModelTest.cpp
  DEPENDS grainbridge::dem MPI_RANKS 1 2)
