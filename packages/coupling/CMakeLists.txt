gb_add_package(NAME coupling
  SOURCES
    src/ArlequinCoupling.cpp
    src/BridgingScaleCoupling.cpp
    src/BridgingScaleProjection.cpp
    src/ContinuumCalibration.cpp
    src/CoupledModelEvaluator.cpp
    src/CouplingStrategyFactory.cpp
    src/EnergyPartition.cpp
    src/GhostParticleInterpolation.cpp
    src/InterfaceCoupling.cpp
    src/OverlapRegions.cpp
    src/PartitionWeights.cpp
    src/SparseOperators.cpp
    src/WeightedCellKernel.cpp
  DEPENDS grainbridge::core grainbridge::dem grainbridge::micropolar LAPACK::LAPACK)
