#pragma once
/// \file LoadSteppingSolver.hpp
/// \brief Static equilibrium in load steps, each solved by Piro's NOX solver.

#include <Thyra_LinearOpWithSolveFactoryBase.hpp>

#include "grainbridge/solvers/PiroStyleSolver.hpp"

namespace grainbridge::solvers {

/// \brief Solves f_int(x, qhat(t_k)) = f_ext(t_k) for k = 1..N at pseudo-times
/// t_k = k * Final Time / N (x'' = 0), each step a Piro::NOXSolver (built by
/// Piro::SolverFactory with Solver Type NOX) started from the previous solution.
///
/// With Ramp functions for the loads and prescribed displacements, t is the load factor of
/// classical load stepping. Each step must converge, or the run stops with the residual history.
class LoadSteppingSolver : public PiroStyleSolver {
 public:
  /// \param piroParams the scene's "Piro" list: its "NOX" sublist goes to Piro, "Load Stepping"
  /// and "Newton" are read here.
  LoadSteppingSolver(const Teuchos::RCP<Teuchos::ParameterList>& piroParams,
                     const Teuchos::RCP<Thyra::ModelEvaluator<double>>& model,
                     const Teuchos::RCP<Thyra::LinearOpWithSolveFactoryBase<double>>& lows,
                     const Teuchos::RCP<Piro::ObserverBase<double>>& observer);
  static Teuchos::RCP<const Teuchos::ParameterList> getValidParameters();

 private:
  void evalModelImpl(const Thyra::ModelEvaluatorBase::InArgs<double>& in,
                     const Thyra::ModelEvaluatorBase::OutArgs<double>& out) const override;

  Teuchos::RCP<Teuchos::ParameterList> piroParams_;
  Teuchos::RCP<Thyra::LinearOpWithSolveFactoryBase<double>> lows_;
};

}  // namespace grainbridge::solvers
