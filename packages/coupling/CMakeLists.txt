gb_add_package(NAME coupling
  SOURCES
    src/BridgingScaleProjection.cpp
    src/EnergyPartition.cpp
    src/GhostParticleInterpolation.cpp
    src/OverlapRegions.cpp
  DEPENDS grainbridge::core)
