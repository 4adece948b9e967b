#include "grainbridge/solvers/NewmarkSolver.hpp"

#include <limits>
#include <sstream>

#include <NOX_Solver_Generic.H>
#include <Thyra_DefaultModelEvaluatorWithSolveFactory.hpp>
#include <Thyra_NonlinearSolver_NOX.hpp>
#include <Thyra_VectorStdOps.hpp>

#include "grainbridge/core/Errors.hpp"
#include "grainbridge/core/ParameterChecks.hpp"
#include "grainbridge/solvers/MassMatrixInverse.hpp"
#include "grainbridge/solvers/ModelCommunicator.hpp"
#include "grainbridge/solvers/NewmarkStepModel.hpp"
#include "grainbridge/solvers/NoxConfiguration.hpp"

namespace grainbridge::solvers {

using MEB = Thyra::ModelEvaluatorBase;

Teuchos::RCP<const Teuchos::ParameterList> NewmarkSolver::getValidParameters() {
  auto valid = Teuchos::rcp(new Teuchos::ParameterList("Newmark"));
  addTimeWindowParameters(*valid);
  valid->set("Time Step", 1.0e-5, "dt in s (> 0); shrunk to fit t_end exactly");
  valid->set("Beta", 0.25, "Newmark beta, in (0, 0.5]");
  valid->set("Gamma", 0.5, "Newmark gamma, in [0.5, 1]");
  return valid;
}

NewmarkSolver::NewmarkSolver(Teuchos::ParameterList& params, Teuchos::ParameterList& noxParams,
                             const Teuchos::ParameterList& newtonParams,
                             const Teuchos::RCP<Thyra::ModelEvaluator<double>>& model,
                             const Teuchos::RCP<Thyra::LinearOpWithSolveFactoryBase<double>>& lows,
                             const Teuchos::RCP<Piro::ObserverBase<double>>& observer,
                             const std::string& solverType)
    : PiroStyleSolver(model, observer, solverType), nox_(noxParams), newton_(newtonParams), lows_(lows) {
  validateAndSetDefaults(params, *getValidParameters());
  checkTimeWindow(params);
  const double t0 = params.get<double>("Initial Time");
  getPositive(params, "Time Step");
  requireInRange(params, "Beta", params.get<double>("Beta"), 0.0, 0.5);
  requireInRange(params, "Gamma", params.get<double>("Gamma"), 0.5, 1.0, true);
  if (solverType == "Trapezoid Rule" && (params.get<double>("Beta") != 0.25 || params.get<double>("Gamma") != 0.5))
    throw InputError("\"" + params.name() + "\": the Trapezoid Rule is Newmark with Beta = 0.25 and Gamma = 0.5; use Solver Type Newmark for other values");
  double dt = 0.0;
  const long long n = stepsToReach(t0, params.get<double>("Final Time"), params.get<double>("Time Step"), dt);
  if (n > params.get<int>("Maximum Steps")) {
    std::ostringstream os;
    os << solverType << " would need " << n << " steps, more than \"" << parameterPath(params, "Maximum Steps") << "\"";
    throw InputError(os.str());
  }
  params_ = params;
}

void NewmarkSolver::evalModelImpl(const MEB::InArgs<double>& inArgs,
                                  const MEB::OutArgs<double>& outArgs) const {
  const double t0 = params_.get<double>("Initial Time"), t1 = params_.get<double>("Final Time");
  const double beta = params_.get<double>("Beta"), gamma = params_.get<double>("Gamma");
  double dt = 0.0;
  const long long n = stepsToReach(t0, t1, params_.get<double>("Time Step"), dt);
  stats_.timeStep = dt;
  stats_.steps = 0;
  stats_.newtonIterations = 0;
  stats_.maxNewtonIterations = 0;

  const auto [x, v, a, r] = initialState();
  const auto p = loadFactor(inArgs);

  // Initial acceleration: M a_0 = -f(x'' = 0, x_0, t_0).
  {
    auto in = model_->createInArgs();
    in.set_p(0, p);
    in.set_x(x);
    in.set_x_dot(v);
    in.set_x_dot_dot(a);
    in.set_t(t0);
    auto out = model_->createOutArgs();
    out.set_f(r);
    model_->evalModel(in, out);
    // A start in equilibrium (f = 0 exactly, e.g. at rest before the loads begin) has a_0 = 0
    // without a solve: the mass matrix alone may be singular (the Lagrange multipliers of a
    // constrained coupling have no mass), and a_0 = 0 satisfies the constraints' acceleration
    // form C B a_0 = 0 too.
    if (Thyra::norm_inf(*r) == 0.0) {
      Thyra::assign(a.ptr(), 0.0);
    } else {
      MassMatrixInverse Minv(*model_, in, lows_);
      Minv.apply(*r, *a);
      Thyra::scale(-1.0, a.ptr());
    }
  }
  observe(*x, *v, *a, t0);

  auto step = Teuchos::rcp(new NewmarkStepModel(model_, beta, gamma));
  auto withSolver = Teuchos::rcp(new Thyra::DefaultModelEvaluatorWithSolveFactory<double>(step, lows_));
  auto test = Teuchos::rcp(new NewtonConvergenceTest(newton_));
  // Rank 0 of the model's ranks prints (not of MPI_COMM_WORLD: the model may live on a part).
  const bool print = newton_.get<bool>("Print Iterations") && isModelRankZero(*model_);
  auto log = Teuchos::rcp(new NewtonLog(print ? &std::cout : nullptr));
  auto nox = Teuchos::rcp(new Teuchos::ParameterList(nox_));
  configureNox(*nox, test, log);
  Thyra::NOXNonlinearSolver solver;
  solver.setParameterList(nox);
  solver.setModel(withSolver);
  auto base = withSolver->createInArgs();
  base.set_p(0, p);
  solver.setBasePoint(base);

  for (long long k = 1; k <= n; ++k) {
    const double t = t0 + static_cast<double>(k) * dt;
    step->setStep(*x, *v, *a, t, dt);
    // Predictor: constant acceleration guess x_n + dt v_n + dt^2/2 a_n.
    auto guess = x->clone_v();
    Thyra::Vp_StV(guess.ptr(), dt, *v);
    Thyra::Vp_StV(guess.ptr(), 0.5 * dt * dt, *a);
    const auto status = solver.solve(guess.get(), nullptr, nullptr);
    if (status.solveStatus != Thyra::SOLVE_STATUS_CONVERGED) {
      std::ostringstream os;
      os << stats_.solver << ": Newton did not converge in step " << k << " (t = " << t
         << "); residual history:";
      for (double h : log->history()) os << " " << h;
      throw RunError(os.str());
    }
    Thyra::V_V(x.ptr(), *guess);
    step->completeStep(*x, *a, *v);
    recordNewtonStep(k, t, *log);
    observe(*x, *v, *a, t);
  }
  returnFinalState(outArgs, *x);
}

}  // namespace grainbridge::solvers
