gb_add_package(NAME coupling
  SOURCES
    src/GhostParticleInterpolation.cpp
  DEPENDS grainbridge::core)
