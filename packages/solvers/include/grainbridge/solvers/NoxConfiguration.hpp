#pragma once
/// \file NoxConfiguration.hpp
/// \brief Fills a NOX parameter list with grainbridge's defaults, status test and observer.

#include <Teuchos_ParameterList.hpp>

#include "grainbridge/solvers/NewtonConvergenceTest.hpp"
#include "grainbridge/solvers/NewtonLog.hpp"

namespace grainbridge::solvers {

/// \brief Sets, where the scene did not: "Nonlinear Solver" = "Line Search Based", full steps,
/// quiet printing. Always installs \p test as the status test and \p log as the observer, so that
/// every Newton solve has the same scale-free convergence criterion and a residual history.
void configureNox(Teuchos::ParameterList& nox, const Teuchos::RCP<NewtonConvergenceTest>& test,
                  const Teuchos::RCP<NewtonLog>& log);

}  // namespace grainbridge::solvers
