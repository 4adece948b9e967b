#pragma once
/// \file CentralDifferenceSolver.hpp
/// \brief Explicit central differences (velocity Verlet form) for M x'' + f_int(x) = f_ext(t).

#include <Thyra_LinearOpWithSolveFactoryBase.hpp>

#include "grainbridge/solvers/PiroStyleSolver.hpp"

namespace grainbridge::solvers {

/// \brief Explicit, second-order, symplectic time stepping:
///   v_{n+1/2} = v_n + dt/2 a_n,  x_{n+1} = x_n + dt v_{n+1/2},
///   a_{n+1} = -M^-1 f(x'' = 0, x_{n+1}, t_{n+1}),  v_{n+1} = v_{n+1/2} + dt/2 a_{n+1}.
///
/// Selected by Solver Type "Central Difference" or "Velocity Verlet" (Piro 13.2's
/// VelocityVerletSolver cannot run: it casts its InvertMassMatrixDecorator to
/// DefaultModelEvaluatorWithSolveFactory, which fails, see docs/solvers.md). The critical step
/// dt_crit = 2/omega_max of the initial state is estimated (estimateCriticalTimeStep: exact up to
/// 400 free dofs, an O(N) lower bound above) unless a Time Step is given with Check Time Step
/// false; the run refuses dt > dt_crit unless "Allow Unstable Time Step" is set.
class CentralDifferenceSolver : public PiroStyleSolver {
 public:
  CentralDifferenceSolver(Teuchos::ParameterList& params,
                          const Teuchos::RCP<Thyra::ModelEvaluator<double>>& model,
                          const Teuchos::RCP<Thyra::LinearOpWithSolveFactoryBase<double>>& lows,
                          const Teuchos::RCP<Piro::ObserverBase<double>>& observer,
                          const std::string& solverType = "Central Difference");
  static Teuchos::RCP<const Teuchos::ParameterList> getValidParameters();

 private:
  void evalModelImpl(const Thyra::ModelEvaluatorBase::InArgs<double>& in,
                     const Thyra::ModelEvaluatorBase::OutArgs<double>& out) const override;

  Teuchos::ParameterList params_;
  Teuchos::RCP<Thyra::LinearOpWithSolveFactoryBase<double>> lows_;
};

}  // namespace grainbridge::solvers
