gb_add_package(NAME coupling
  SOURCES
    src/BridgingScaleProjection.cpp
    src/GhostParticleInterpolation.cpp
  DEPENDS grainbridge::core)
