#include "grainbridge/solvers/CentralDifferenceSolver.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include <Teuchos_StandardParameterEntryValidators.hpp>
#include <Thyra_VectorStdOps.hpp>

#include "grainbridge/core/Errors.hpp"
#include "grainbridge/core/ParameterChecks.hpp"
#include "grainbridge/solvers/CriticalTimeStep.hpp"
#include "grainbridge/solvers/MassMatrixInverse.hpp"

namespace grainbridge::solvers {

using MEB = Thyra::ModelEvaluatorBase;

Teuchos::RCP<const Teuchos::ParameterList> CentralDifferenceSolver::getValidParameters() {
  auto valid = Teuchos::rcp(new Teuchos::ParameterList("Central Difference"));
  addTimeWindowParameters(*valid);
  valid->set("Time Step", 0.0,
             "dt in s; 0 means Critical Step Fraction * dt_crit. Shrunk to fit t_end exactly");
  valid->set("Critical Step Fraction", 0.5, "dt / dt_crit when Time Step is 0 (> 0)");
  Teuchos::setStringToIntegralParameter<CriticalStepMethod>(
      "Critical Step Estimate", "Automatic",
      "How dt_crit is obtained: Automatic (the exact eigenvalue, LAPACK, up to 400 free dofs; above "
      "that the O(N) Gershgorin lower bound of dt_crit), Eigenvalue (exact at any size: Anasazi above "
      "400 dofs, the bound if it does not converge) or Gershgorin Bound (the bound at any size)",
      Teuchos::tuple<std::string>("Automatic", "Eigenvalue", "Gershgorin Bound"),
      Teuchos::tuple<CriticalStepMethod>(CriticalStepMethod::Automatic, CriticalStepMethod::Eigenvalue,
                                         CriticalStepMethod::Bound),
      valid.get());
  valid->set("Check Time Step", true,
             "With a given Time Step: estimate dt_crit anyway and refuse dt > dt_crit; false skips the "
             "estimate (nothing is computed before the first step)");
  valid->set("Allow Unstable Time Step", false,
             "Run even if dt > dt_crit (the run then stops at the first non-finite state)");
  return valid;
}

CentralDifferenceSolver::CentralDifferenceSolver(
    Teuchos::ParameterList& params, const Teuchos::RCP<Thyra::ModelEvaluator<double>>& model,
    const Teuchos::RCP<Thyra::LinearOpWithSolveFactoryBase<double>>& lows,
    const Teuchos::RCP<Piro::ObserverBase<double>>& observer, const std::string& solverType)
    : PiroStyleSolver(model, observer, solverType), lows_(lows) {
  validateAndSetDefaults(params, *getValidParameters());
  checkTimeWindow(params);
  getNonNegative(params, "Time Step");
  getPositive(params, "Critical Step Fraction");
  params_ = params;
}

void CentralDifferenceSolver::evalModelImpl(const MEB::InArgs<double>& inArgs,
                                            const MEB::OutArgs<double>& outArgs) const {
  const double t0 = params_.get<double>("Initial Time"), t1 = params_.get<double>("Final Time");
  const auto [x, v, a, r] = initialState();

  auto in = model_->createInArgs();
  in.set_p(0, loadFactor(inArgs));
  in.set_x(x);
  in.set_x_dot(v);
  in.set_x_dot_dot(a);  // zero: f then holds f_int - f_ext (+ prescribed inertia)
  in.set_t(t0);
  auto out = model_->createOutArgs();
  out.set_f(r);

  // A diagonal M is inverted entry by entry; any other (a consistent FE mass, the coupled B^T M B
  // with ghosts inside elements) is factored once and solved in every step, and the critical step
  // is that of the pencil (K, M).
  MassMatrixInverse Minv(*model_, in, lows_);
  const double dtUser = params_.get<double>("Time Step");
  // A given step is checked unless the scene says not to; only then is nothing estimated.
  const bool estimate = dtUser == 0.0 || params_.get<bool>("Check Time Step");
  CriticalStepEstimate crit;
  if (estimate) {
    const auto methods = Teuchos::rcp_dynamic_cast<
        const Teuchos::StringToIntegralParameterEntryValidator<CriticalStepMethod>>(
        getValidParameters()->getEntry("Critical Step Estimate").validator(), true);
    crit = estimateCriticalTimeStep(
        *model_, in, Minv, methods->getIntegralValue(params_.get<std::string>("Critical Step Estimate")));
    stats_.criticalTimeStep = crit.timeStep;
    stats_.criticalStepMethod = crit.method;
  } else {
    stats_.criticalStepMethod = "not computed (Time Step given, Check Time Step = false)";
  }
  double dt = dtUser > 0.0 ? dtUser : params_.get<double>("Critical Step Fraction") * crit.timeStep;
  if (!std::isfinite(dt)) dt = t1 - t0;
  const long long n = stepsToReach(t0, t1, dt, dt);
  if (estimate && dt > crit.timeStep && !params_.get<bool>("Allow Unstable Time Step")) {
    std::ostringstream os;
    os << "time step dt = " << dt << " s exceeds the critical step dt_crit = " << crit.timeStep << " s of "
       << stats_.solver << " (" << crit.method << "; ratio " << dt / crit.timeStep << "): allowed (0, "
       << crit.timeStep << "]; ";
    if (!crit.exact)
      os << "the bound is a guaranteed lower bound of dt_crit, the exact limit may be larger: set "
            "\"Critical Step Estimate\" to Eigenvalue to compute it, ";
    os << "set \"Allow Unstable Time Step\" to run anyway";
    throw InputError(os.str());
  }
  if (n > params_.get<int>("Maximum Steps")) {
    std::ostringstream os;
    os << stats_.solver << " would need " << n << " steps of dt = " << dt
       << " s, more than \"Maximum Steps\" = " << params_.get<int>("Maximum Steps");
    throw InputError(os.str());
  }
  stats_.timeStep = dt;
  stats_.steps = 0;

  // a_0 = -M^-1 f(x_0)
  model_->evalModel(in, out);
  Minv.apply(*r, *a);
  Thyra::scale(-1.0, a.ptr());
  observe(*x, *v, *a, t0);

  auto zero = Thyra::createMember(model_->get_x_space());
  Thyra::assign(zero.ptr(), 0.0);
  in.set_x_dot_dot(zero);
  for (long long k = 1; k <= n; ++k) {
    const double t = t0 + static_cast<double>(k) * dt;
    Thyra::Vp_StV(v.ptr(), 0.5 * dt, *a);
    Thyra::Vp_StV(x.ptr(), dt, *v);
    in.set_t(t);
    model_->evalModel(in, out);
    Minv.apply(*r, *a);
    Thyra::scale(-1.0, a.ptr());
    Thyra::Vp_StV(v.ptr(), 0.5 * dt, *a);
    stats_.steps = k;
    stats_.finalTime = t;
    observe(*x, *v, *a, t);
  }
  returnFinalState(outArgs, *x);
}

}  // namespace grainbridge::solvers
