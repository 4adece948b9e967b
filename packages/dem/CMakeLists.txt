gb_add_package(NAME dem
  SOURCES
    src/BondLawRegistry.cpp
    src/HertzMindlinBond.cpp
    src/LinearBond.cpp
    src/ParticleChain.cpp
    src/ParticleChainKernel.cpp
    src/ParticleChainModel.cpp
  DEPENDS grainbridge::core)
