#pragma once
/// \file NewmarkSolver.hpp
/// \brief Implicit Newmark time stepping with a NOX Newton solve per step.

#include <Thyra_LinearOpWithSolveFactoryBase.hpp>

#include "grainbridge/solvers/PiroStyleSolver.hpp"

namespace grainbridge::solvers {

/// \brief Newmark's method (default beta = 1/4, gamma = 1/2: average acceleration, the
/// trapezoidal rule, unconditionally stable and energy conserving for linear systems).
///
/// Each step solves NewmarkStepModel's residual for x_{n+1} with NOX (Thyra::NOXNonlinearSolver)
/// and a Stratimikos linear solver. Selected by Solver Type "Newmark" or "Trapezoid Rule" (for the
/// latter beta and gamma are fixed at 1/4 and 1/2); Piro's own TrapezoidRuleSolver needs a
/// Piro::TransientDecorator model and is not used (docs/solvers.md).
class NewmarkSolver : public PiroStyleSolver {
 public:
  NewmarkSolver(Teuchos::ParameterList& params, Teuchos::ParameterList& noxParams,
                const Teuchos::ParameterList& newtonParams,
                const Teuchos::RCP<Thyra::ModelEvaluator<double>>& model,
                const Teuchos::RCP<Thyra::LinearOpWithSolveFactoryBase<double>>& lows,
                const Teuchos::RCP<Piro::ObserverBase<double>>& observer,
                const std::string& solverType = "Newmark");
  static Teuchos::RCP<const Teuchos::ParameterList> getValidParameters();

 private:
  void evalModelImpl(const Thyra::ModelEvaluatorBase::InArgs<double>& in,
                     const Thyra::ModelEvaluatorBase::OutArgs<double>& out) const override;

  Teuchos::ParameterList params_, nox_, newton_;
  Teuchos::RCP<Thyra::LinearOpWithSolveFactoryBase<double>> lows_;
};

}  // namespace grainbridge::solvers
