gb_add_package(NAME solvers
  SOURCES
    src/CentralDifferenceSolver.cpp
    src/CriticalTimeStep.cpp
    src/LinearSolverFactory.cpp
    src/LoadSteppingSolver.cpp
    src/MassMatrixInverse.cpp
    src/ModelCommunicator.cpp
    src/NewmarkSolver.cpp
    src/NewtonConvergenceTest.cpp
    src/NewtonLog.cpp
    src/NoxConfiguration.cpp
    src/PartitionedSolver.cpp
    src/PiroStyleSolver.cpp
    src/SolverFactory.cpp
  DEPENDS grainbridge::core)
