/// \file CentralDifferenceStepper.cpp
/// \brief Explicit central differences in velocity-Verlet form, "Central Difference" and
/// "Velocity Verlet".

#include <cmath>
#include <memory>
#include <sstream>
#include <utility>

#include <Teuchos_StandardParameterEntryValidators.hpp>
#include <Thyra_TpetraThyraWrappers.hpp>
#include <Thyra_TpetraVector.hpp>
#include <Thyra_VectorStdOps.hpp>
#include <Tpetra_Vector.hpp>

#include "grainbridge/core/Errors.hpp"
#include "grainbridge/core/FirstNonFinite.hpp"
#include "grainbridge/core/ParameterChecks.hpp"
#include "grainbridge/solvers/CriticalTimeStep.hpp"
#include "grainbridge/solvers/ForceJump.hpp"
#include "grainbridge/solvers/MassMatrixInverse.hpp"
#include "grainbridge/solvers/StepperRegistry.hpp"
#include "grainbridge/solvers/TimeStepControl.hpp"

namespace grainbridge::solvers {

namespace {

using Extract = Thyra::TpetraOperatorVectorExtraction<double, LO, GO, Node>;
using TpetraThyraVector = Thyra::TpetraVector<double, LO, GO, Node>;

/// The Tpetra vector behind \p v, or null if \p v is not a Thyra wrapper of one.
Teuchos::RCP<Vector> tpetraBehind(const Teuchos::RCP<Thyra::VectorBase<double>>& v) {
  if (Teuchos::rcp_dynamic_cast<TpetraThyraVector>(v).is_null()) return Teuchos::null;
  return Extract::getTpetraVector(v);
}

using StepMethodValidator = Teuchos::StringToIntegralParameterEntryValidator<CriticalStepMethod>;

Teuchos::RCP<const Teuchos::ParameterList> validParameters() {
  auto valid = Teuchos::rcp(new Teuchos::ParameterList("Central Difference"));
  TimeStepControl::addValidParameters(*valid, 0.0,
                                      "dt in s; 0 means Critical Step Fraction * dt_crit. Shrunk to fit t_end exactly",
                                      false);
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

/// \brief Explicit, second-order, symplectic central differences:
///   v_{n+1/2} = v_n + dt/2 a_n,  x_{n+1} = x_n + dt v_{n+1/2},
///   a_{n+1} = -M^-1 f(x'' = 0, x_{n+1}, t_{n+1}),  v_{n+1} = v_{n+1/2} + dt/2 a_{n+1}
/// (Hughes 1987, sec. 9.1). A diagonal M is inverted entry by entry; any other (a consistent FE
/// mass, the coupled B^T M B with ghosts inside elements) is factored once and solved every step.
/// Stable for dt <= dt_crit = 2 / omega_max (CriticalTimeStep).
///
/// *Fused step.* With a diagonal M and Tpetra vectors (every module of grainbridge), a step is two
/// passes over the local entries around the evaluation instead of five Thyra operations:
/// kick-drift v += dt/2 a, x += dt v in one, and a = -M^-1 r, v += dt/2 a in the other, which also
/// finds the first non-finite entry of x' and x'' (RateCheck: the solver agrees on it in one
/// reduction, no scan of its own). The evaluation is made with x'' unset, which the model reads as
/// zero (every model of grainbridge does), so that it adds no inertia. The arithmetic is that of
/// the Thyra path operation by operation, so both give the same states (to the sign of a zero).
/// Anything else (a factored mass, vectors of another kind) takes the Thyra path.
///
/// *Two sets of vectors* (Stepper::keepsPreviousState): each step reads (x_n, v_n, a_n) and
/// writes (x_{n+1}, v_{n+1}, a_{n+1}) into the stepper's second set, which it then swaps into
/// the state. A step moves the same bytes as one in place, and the last good state survives a
/// step that fails, so no observer copies the states it skips (at 1e5 grains those copies were
/// 13 % of a run; docs/performance.md, section 9).
///
/// *A force that jumps* (a bond breaks at x_{n+1}, BranchingResidual): the closing half kick
/// takes the left limit of the force, v_{n+1} = v_{n+1/2} + dt/2 a^-_{n+1} with
/// a^- = a^+ - M^-1 (f^- - f^+), and a_{n+1} = a^+ (the broken bond's) opens the next step. The
/// bond then breaks at x_{n+1} itself, each step integrates one smooth force, and the energy
/// balance keeps its O(dt^2) (BranchingResidual explains the O(dt) it otherwise has). A model
/// without the interface, or an evaluation in which nothing changed branch, costs nothing more:
/// the model agrees on the flag in the reduction its evaluation already makes.
class CentralDifferenceStepper : public Stepper {
 public:
  explicit CentralDifferenceStepper(const Teuchos::ParameterList& p)
      : fraction_(getPositive(p, "Critical Step Fraction")),
        method_(Teuchos::rcp_dynamic_cast<const StepMethodValidator>(
                    validParameters()->getEntry("Critical Step Estimate").validator(), true)
                    ->getIntegralValue(p.get<std::string>("Critical Step Estimate"))),
        check_(p.get<bool>("Check Time Step")),
        allowUnstable_(p.get<bool>("Allow Unstable Time Step")) {}

  int order() const override { return 2; }
  bool choosesTimeStep() const override { return true; }
  bool canFail() const override { return false; }
  bool keepsPreviousState() const override { return true; }
  SolutionState previousState() const override { return {next_.x, next_.v, next_.a}; }

  void initialize(const StepperContext& context, SolutionState& state) override {
    model_ = context.model;
    name_ = context.name;
    Thyra::assign(state.a.ptr(), 0.0);
    in_ = model_->createInArgs();
    in_.set_p(0, context.loadFactor);
    in_.set_x(state.x);
    in_.set_x_dot(state.v);
    in_.set_x_dot_dot(state.a);  // zero: f then holds f_int - f_ext (+ prescribed inertia)
    in_.set_t(state.t);
    next_ = SolutionState{state.x->clone_v(), state.v->clone_v(), state.a->clone_v()};
    r_ = Thyra::createMember(model_->get_f_space());
    out_ = model_->createOutArgs();
    out_.set_f(r_);
    massInverse_ = std::make_unique<MassMatrixInverse>(*model_, in_, context.linearSolver);
    zero_ = Thyra::createMember(model_->get_x_space());
    Thyra::assign(zero_.ptr(), 0.0);
    in_.set_x_dot_dot(zero_);
    fused_ = massInverse_->isDiagonal() && nonnull(tpetraBehind(state.x)) && nonnull(tpetraBehind(state.v)) &&
             nonnull(tpetraBehind(state.a)) && nonnull(tpetraBehind(next_.x)) && nonnull(tpetraBehind(next_.v)) &&
             nonnull(tpetraBehind(next_.a)) && nonnull(tpetraBehind(r_)) &&
             nonnull(Teuchos::rcp_dynamic_cast<const TpetraThyraVector>(massInverse_->inverseDiagonal()));
    if (fused_) in_.set_x_dot_dot(Teuchos::null);
    jump_ = std::make_unique<ForceJump>(*model_);
    jumpRate_ = Teuchos::null;  // made in the model's space at its first break (a layout change changes it)
    // a_0 = -M^-1 f(x_0)
    model_->evalModel(in_, out_);
    accelerationFromResidual(*state.a);
  }

  double proposeTimeStep(double requested, SolverStatistics& stats) override {
    // A given step is checked unless the scene says not to; only then is nothing estimated.
    estimated_ = requested == 0.0 || check_;
    if (estimated_) {
      crit_ = estimateCriticalTimeStep(*model_, in_, *massInverse_, method_);
      stats.criticalTimeStep = crit_.timeStep;
      stats.criticalStepMethod = crit_.method;
    } else {
      stats.criticalStepMethod = "not computed (Time Step given, Check Time Step = false)";
    }
    return requested > 0.0 ? requested : fraction_ * crit_.timeStep;
  }

  void checkTimeStep(double dt) const override {
    if (!estimated_ || dt <= crit_.timeStep || allowUnstable_) return;
    std::ostringstream os;
    os << "time step dt = " << dt << " s exceeds the critical step dt_crit = " << crit_.timeStep << " s of "
       << name_ << " (" << crit_.method << "; ratio " << dt / crit_.timeStep << "): allowed (0, "
       << crit_.timeStep << "]; ";
    if (!crit_.exact)
      os << "the bound is a guaranteed lower bound of dt_crit, the exact limit may be larger: set "
            "\"Critical Step Estimate\" to Eigenvalue to compute it, ";
    os << "set \"Allow Unstable Time Step\" to run anyway";
    throw InputError(os.str());
  }

  StepResult takeStep(SolutionState& state, double dt, double tNext) override {
    StepResult result = fused_ ? fusedStep(state, dt, tNext) : thyraStep(state, dt, tNext);
    // The new state was written into next_; the one it came from becomes the second set.
    std::swap(state.x, next_.x);
    std::swap(state.v, next_.v);
    std::swap(state.a, next_.a);
    return result;
  }

 private:
  /// a = -M^-1 r
  void accelerationFromResidual(Thyra::VectorBase<double>& a) const {
    massInverse_->apply(*r_, a);
    Thyra::scale(-1.0, Teuchos::ptrFromRef(a));
  }

  /// The step with Thyra operations, from \p state into next_.
  StepResult thyraStep(const SolutionState& state, double dt, double tNext) {
    Thyra::V_VpStV(next_.v.ptr(), *state.v, 0.5 * dt, *state.a);
    Thyra::V_VpStV(next_.x.ptr(), *state.x, dt, *next_.v);
    in_.set_x(next_.x);
    in_.set_x_dot(next_.v);
    in_.set_t(tNext);
    model_->evalModel(in_, out_);
    accelerationFromResidual(*next_.a);
    Thyra::Vp_StV(next_.v.ptr(), 0.5 * dt, *next_.a);
    if (jump_->branched()) {
      // v_{n+1} += dt/2 (a^- - a^+), a^- - a^+ = -M^-1 (f^- - f^+)
      if (is_null(jumpRate_)) jumpRate_ = Thyra::createMember(model_->get_x_space());
      massInverse_->apply(jump_->jump(), *jumpRate_);
      Thyra::Vp_StV(next_.v.ptr(), -0.5 * dt, *jumpRate_);
    }
    return {};
  }

  /// The fused step (see the class), from \p state into next_: two passes over the local entries,
  /// the rates checked in the second.
  StepResult fusedStep(const SolutionState& state, double dt, double tNext) {
    const double h = 0.5 * dt;
    {
      auto x0 = tpetraBehind(state.x)->getLocalViewHost(Tpetra::Access::ReadOnly);
      auto v0 = tpetraBehind(state.v)->getLocalViewHost(Tpetra::Access::ReadOnly);
      auto a0 = tpetraBehind(state.a)->getLocalViewHost(Tpetra::Access::ReadOnly);
      auto x = tpetraBehind(next_.x)->getLocalViewHost(Tpetra::Access::OverwriteAll);
      auto v = tpetraBehind(next_.v)->getLocalViewHost(Tpetra::Access::OverwriteAll);
      const std::size_t n = x.extent(0);
      const double* x0p = x0.data();
      const double* v0p = v0.data();
      const double* a0p = a0.data();
      double* xp = x.data();
      double* vp = v.data();
      for (std::size_t i = 0; i < n; ++i) {
        const double vi = v0p[i] + h * a0p[i];
        vp[i] = vi;
        xp[i] = x0p[i] + dt * vi;
      }
    }
    in_.set_x(next_.x);
    in_.set_x_dot(next_.v);
    in_.set_t(tNext);
    model_->evalModel(in_, out_);
    StepResult result;
    result.rates.made = true;
    {
      const auto minv = Extract::getConstTpetraVector(massInverse_->inverseDiagonal())->getLocalViewHost(Tpetra::Access::ReadOnly);
      auto r = Extract::getConstTpetraVector(r_.getConst())->getLocalViewHost(Tpetra::Access::ReadOnly);
      auto v = tpetraBehind(next_.v)->getLocalViewHost(Tpetra::Access::ReadWrite);
      auto a = tpetraBehind(next_.a)->getLocalViewHost(Tpetra::Access::OverwriteAll);
      const std::size_t n = v.extent(0);
      const double* mp = minv.data();
      const double* rp = r.data();
      double* vp = v.data();
      double* ap = a.data();
      std::uint64_t bad = 0;
      for (std::size_t i = 0; i < n; ++i) {
        const double ai = -(mp[i] * rp[i]);
        const double vi = vp[i] + h * ai;
        ap[i] = ai;
        vp[i] = vi;
        bad |= FirstNonFinite::flag(ai) | FirstNonFinite::flag(vi);
      }
      result.rates.velocity = bad ? FirstNonFinite::firstIn(vp, n) : FirstNonFinite::kNone;
      result.rates.acceleration = bad ? FirstNonFinite::firstIn(ap, n) : FirstNonFinite::kNone;
    }
    if (jump_->branched()) {
      // The same arithmetic as the Thyra path: v_{n+1} += dt/2 (-(M^-1 (f^- - f^+))).
      const auto minv = Extract::getConstTpetraVector(massInverse_->inverseDiagonal())->getLocalViewHost(Tpetra::Access::ReadOnly);
      auto J = jump_->tpetraJump()->getLocalViewHost(Tpetra::Access::ReadOnly);
      auto v = tpetraBehind(next_.v)->getLocalViewHost(Tpetra::Access::ReadWrite);
      for (std::size_t i = 0; i < v.extent(0); ++i) v(i, 0) += -h * (minv(i, 0) * J(i, 0));
    }
    return result;
  }

  double fraction_;
  CriticalStepMethod method_;
  bool check_, allowUnstable_;
  Teuchos::RCP<Thyra::ModelEvaluator<double>> model_;
  std::string name_;
  Thyra::ModelEvaluatorBase::InArgs<double> in_;
  Thyra::ModelEvaluatorBase::OutArgs<double> out_;
  Teuchos::RCP<Thyra::VectorBase<double>> r_, zero_;
  SolutionState next_;  ///< the second set of vectors: the new state is written here, then swapped
  std::unique_ptr<ForceJump> jump_;                 ///< f^- - f^+ where a bond broke
  Teuchos::RCP<Thyra::VectorBase<double>> jumpRate_;  ///< M^-1 (f^- - f^+)
  std::unique_ptr<MassMatrixInverse> massInverse_;
  CriticalStepEstimate crit_;
  bool estimated_ = false;
  bool fused_ = false;  ///< diagonal mass, Tpetra vectors: the fused step
};

}  // namespace

void registerCentralDifferenceStepper(StepperRegistry& registry) {
  const auto create = [](const Teuchos::ParameterList& p) -> std::unique_ptr<Stepper> {
    return std::make_unique<CentralDifferenceStepper>(p);
  };
  registry.add("Central Difference", "explicit central differences (velocity Verlet form), order 2",
               validParameters, create);
  registry.add("Velocity Verlet", "the same scheme as Central Difference", validParameters, create);
}

}  // namespace grainbridge::solvers
