#include "grainbridge/solvers/PiroStyleSolver.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <utility>

#include <Teuchos_CommHelpers.hpp>
#include <Thyra_TpetraThyraWrappers.hpp>
#include <Thyra_VectorStdOps.hpp>
#include <Tpetra_Vector.hpp>

#include "grainbridge/core/Errors.hpp"
#include "grainbridge/core/FirstNonFinite.hpp"
#include "grainbridge/core/ParameterChecks.hpp"
#include "grainbridge/core/StopRequest.hpp"
#include "grainbridge/core/Types.hpp"
#include "grainbridge/core/UnknownDescription.hpp"
#include "grainbridge/solvers/NewtonLog.hpp"

namespace grainbridge::solvers {

using MEB = Thyra::ModelEvaluatorBase;
using Extract = Thyra::TpetraOperatorVectorExtraction<double, LO, GO, Node>;

PiroStyleSolver::PiroStyleSolver(const Teuchos::RCP<Thyra::ModelEvaluator<double>>& model,
                                 const Teuchos::RCP<Piro::ObserverBase<double>>& observer,
                                 std::string name)
    : model_(model), observer_(observer) {
  stats_.solver = std::move(name);
  stats_.origin = "grainbridge";
}

Teuchos::RCP<const Thyra::VectorSpaceBase<double>> PiroStyleSolver::get_p_space(int l) const {
  return model_->get_p_space(l);
}

Teuchos::RCP<const Thyra::VectorSpaceBase<double>> PiroStyleSolver::get_g_space(int j) const {
  TEUCHOS_TEST_FOR_EXCEPTION(j != 0, std::out_of_range, "the only response is the final state");
  return model_->get_x_space();
}

MEB::InArgs<double> PiroStyleSolver::getNominalValues() const {
  auto in = createInArgs();
  in.set_p(0, model_->getNominalValues().get_p(0));
  return in;
}

MEB::InArgs<double> PiroStyleSolver::createInArgs() const {
  MEB::InArgsSetup<double> in;
  in.setModelEvalDescription(stats_.solver);
  in.set_Np(1);
  return in;
}

MEB::OutArgs<double> PiroStyleSolver::createOutArgsImpl() const {
  MEB::OutArgsSetup<double> out;
  out.setModelEvalDescription(stats_.solver);
  out.set_Np_Ng(1, 1);
  return out;
}

Teuchos::RCP<const Thyra::VectorBase<double>> PiroStyleSolver::loadFactor(
    const MEB::InArgs<double>& in) const {
  return nonnull(in.get_p(0)) ? in.get_p(0) : model_->getNominalValues().get_p(0);
}

void PiroStyleSolver::returnFinalState(const MEB::OutArgs<double>& out,
                                       const Thyra::VectorBase<double>& x) const {
  if (nonnull(out.get_g(0))) Thyra::V_V(out.get_g(0).ptr(), x);
}

void PiroStyleSolver::observe(const Thyra::VectorBase<double>& x, const Thyra::VectorBase<double>& v,
                              const Thyra::VectorBase<double>& a, double t, const RateCheck* check) const {
  try {
    checkedObserve(x, v, a, t, check);
  } catch (...) {
    // The step whose state cannot be observed is not complete: the last good one is the previous.
    if (stats_.steps > 0) --stats_.steps;
    throw;
  }
  // The step is complete and written: the point where a run asked to stop (on any rank) stops,
  // on every rank after the same step.
  const auto tx = Extract::getConstTpetraVector(Teuchos::rcpFromRef(x));
  const int signal = StopRequest::agreed(*tx->getMap()->getComm());
  if (stepEnd_) stepEnd_(StepEnd{x, v, a, t, stats_, signal != 0});
  if (signal) {
    std::ostringstream os;
    os << "interrupted by " << StopRequest::name(signal) << " after step " << stats_.steps << " (t = " << t << ")";
    throw Interrupted(signal, os.str());
  }
}

namespace {
/// Local index of the first non-finite entry of \p v, or FirstNonFinite::kNone.
LO firstNonFinite(const Vector& v) {
  auto view = v.getLocalViewHost(Tpetra::Access::ReadOnly);
  return FirstNonFinite::firstIn(view.data(), view.extent(0));
}
}  // namespace

void PiroStyleSolver::checkedObserve(const Thyra::VectorBase<double>& x, const Thyra::VectorBase<double>& v,
                                     const Thyra::VectorBase<double>& a, double t, const RateCheck* check) const {
  // No non-finite state reaches an observer (so none is written): the model checks the
  // displacements it is evaluated at; the rates are checked here, from the stepper's scan when it
  // made one in its own pass, and agreed on in one reduction: [first bad velocity, first bad
  // acceleration] global ids, the minimum over the ranks of each.
  const auto tv = Extract::getConstTpetraVector(Teuchos::rcpFromRef(v));
  const auto ta = Extract::getConstTpetraVector(Teuchos::rcpFromRef(a));
  const LO localBad[2] = {check ? check->velocity : firstNonFinite(*tv), check ? check->acceleration : firstNonFinite(*ta)};
  const Map& map = *tv->getMap();
  const long long none = std::numeric_limits<long long>::max();
  long long bad[2], first[2];
  for (int k = 0; k < 2; ++k) bad[k] = localBad[k] < 0 ? none : static_cast<long long>(map.getGlobalElement(localBad[k]));
  Teuchos::reduceAll<int, long long>(*map.getComm(), Teuchos::REDUCE_MIN, 2, bad, first);
  const int k = first[0] != none ? 0 : first[1] != none ? 1 : -1;
  if (k >= 0) {
    std::ostringstream os;
    const std::string where = describeUnknown(*map.getComm(), dynamic_cast<const UnknownDescription*>(model_.get()),
                                              first[k], bad[k] == first[k]);
    os << stats_.origin << ": non-finite " << (k == 0 ? "velocity" : "acceleration") << " at " << where << " (t = " << t << ")";
    throw RunError(os.str());
  }
  if (nonnull(observer_)) observer_->observeSolution(x, v, a, t);
}

void PiroStyleSolver::setResume(ResumePoint /*resume*/) {
  throw std::logic_error(resumeLimitation());
}

void PiroStyleSolver::setLayoutChange(Integrator::ChangeLayout /*change*/) {
  throw InputError(layoutChangeLimitation());
}

std::string PiroStyleSolver::layoutChangeLimitation() const {
  return "solver \"" + stats_.solver + "\" cannot continue on another model during a run (only the transient "
         "steppers can)";
}

void PiroStyleSolver::recordNewtonStep(long long step, double t, const NewtonLog& log) const {
  stats_.steps = step;
  stats_.finalTime = t;
  stats_.newtonIterations += log.iterations();
  stats_.maxNewtonIterations = std::max<long long>(stats_.maxNewtonIterations, log.iterations());
  stats_.lastResidualHistory = log.history();
}

Teuchos::RCP<Thyra::LinearOpBase<double>> evaluateW(
    const Thyra::ModelEvaluator<double>& model, const MEB::InArgs<double>& point, double alpha,
    double beta, double xddCoeff) {
  auto in = model.createInArgs();
  in.setArgs(point, true);
  in.set_alpha(alpha);
  in.set_beta(beta);
  in.set_W_x_dot_dot_coeff(xddCoeff);
  auto out = model.createOutArgs();
  auto W = model.create_W_op();
  out.set_W_op(W);
  model.evalModel(in, out);
  return W;
}


}  // namespace grainbridge::solvers
