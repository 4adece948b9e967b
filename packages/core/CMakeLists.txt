gb_add_package(NAME core
  SOURCES
    src/AllocatorPolicy.cpp
    src/BoundaryConditions.cpp
    src/ChainTopology.cpp
    src/DofSplit.cpp
    src/MechanicsModelEvaluator.cpp
    src/ParameterChecks.cpp
    src/RankZero.cpp
    src/StrictXmlSceneReader.cpp
    src/TimeFunction.cpp
    src/UnknownDescription.cpp
  DEPENDS grainbridge::trilinos METIS::METIS)
