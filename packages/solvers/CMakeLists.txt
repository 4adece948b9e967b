gb_add_package(NAME solvers
  SOURCES
    src/CentralDifferenceStepper.cpp
    src/CriticalTimeStep.cpp
    src/GeneralizedAlphaStepper.cpp
    src/Integrator.cpp
    src/LinearSolverFactory.cpp
    src/LoadSteppingSolver.cpp
    src/MassMatrixInverse.cpp
    src/ModelCommunicator.cpp
    src/NewmarkFamilyStepper.cpp
    src/NewmarkStepper.cpp
    src/NewtonConvergenceTest.cpp
    src/NewtonLog.cpp
    src/NoxConfiguration.cpp
    src/PartitionedSolver.cpp
    src/PiroStyleSolver.cpp
    src/SolverFactory.cpp
    src/StepperRegistry.cpp
    src/TimeStepControl.cpp
    src/TransientSolver.cpp
  DEPENDS grainbridge::core)
