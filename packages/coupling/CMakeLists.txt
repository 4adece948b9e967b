gb_add_package(NAME coupling
  SOURCES
    src/BridgingScaleProjection.cpp
    src/ContinuumCalibration.cpp
    src/EnergyPartition.cpp
    src/GhostParticleInterpolation.cpp
    src/OverlapRegions.cpp
  DEPENDS grainbridge::core grainbridge::dem grainbridge::micropolar)
