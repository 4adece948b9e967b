/// \file MultiTimeStepStepper.cpp
/// \brief "Multi-Time-Step": central differences on two blocks glued by Lagrange multipliers,
/// the fine block at dt, the coarse block at Delta t = m dt (Gravouil & Combescure 2001),
/// derived in docs/theory/coupling.md, section 10.

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>

#include <Teuchos_StandardParameterEntryValidators.hpp>
#include <Thyra_TpetraThyraWrappers.hpp>
#include <Thyra_VectorStdOps.hpp>

#include "grainbridge/core/BlockStructuredModel.hpp"
#include "grainbridge/core/Checkpoint.hpp"
#include "grainbridge/core/Errors.hpp"
#include "grainbridge/core/HistoryDependentModel.hpp"
#include "grainbridge/core/IntegratorEnergyAccount.hpp"
#include "grainbridge/core/ParameterChecks.hpp"
#include "grainbridge/solvers/AbsoluteRowProduct.hpp"
#include "grainbridge/solvers/CriticalTimeStep.hpp"
#include "grainbridge/solvers/ForceJump.hpp"
#include "grainbridge/solvers/MultiplierCondensation.hpp"
#include "grainbridge/solvers/PiroStyleSolver.hpp"
#include "grainbridge/solvers/StepperRegistry.hpp"
#include "grainbridge/solvers/TimeStepControl.hpp"

namespace grainbridge::solvers {

namespace {

using Extract = Thyra::TpetraOperatorVectorExtraction<double, LO, GO, Node>;

Teuchos::RCP<const Teuchos::ParameterList> validParameters() {
  auto valid = Teuchos::rcp(new Teuchos::ParameterList("Multi-Time-Step"));
  TimeStepControl::addValidParameters(
      *valid, 0.0,
      "Delta t in s, the coarse (continuum) step and the step of the outputs; the particles take Delta t / "
      "Time Step Ratio. 0 means Time Step Ratio * Critical Step Fraction * dt_crit of the particles. Shrunk "
      "to fit t_end exactly",
      false);
  valid->set("Time Step Ratio", 1,
             "m = Delta t / dt, an integer >= 1: the particles (fine block) take m central-difference steps "
             "per step of the continuum (coarse block); 1 is single-rate central differences of the glued system");
  valid->set("Critical Step Fraction", 0.5, "dt / dt_crit of the particles when Time Step is 0 (> 0, <= 1)");
  Teuchos::setStringToIntegralParameter<int>(
      "Interface Scheme", "Gravouil-Combescure",
      "How the multipliers glue the two steps (docs/theory/coupling.md section 10): Gravouil-Combescure "
      "(continuous velocities at every particle step, the continuum's velocity interpolated linearly, its "
      "multiplier the last particle step's: dissipates interface energy, stable over 1e5 steps at m = 10) or "
      "Energy Conserving (continuous half-step velocities at every particle step and equal interface "
      "impulses of both blocks: no interface energy and 2-5x smaller probe errors, but a neutral "
      "period-2 multiplier mode that grew unstable in long runs at m = 10)",
      Teuchos::tuple<std::string>("Gravouil-Combescure", "Energy Conserving"), valid.get());
  return valid;
}

/// Thyra view of a Tpetra vector of the model's x space (shares the data).
RCP<Thyra::VectorBase<double>> thyraOf(const RCP<Vector>& v, const RCP<const Thyra::VectorSpaceBase<double>>& space) {
  return Thyra::createVector<double, LO, GO, Node>(v, space);
}

/// \brief Gravouil-Combescure multi-time-step central differences (docs/theory/coupling.md,
/// section 10) on a model with blocks [F | C | Lambda] (BlockStructuredModel::blocksWithMultipliers):
/// F the fine block (particles), C the coarse block (continuum), Lambda the multipliers of linear
/// constraints G_F x_F + G_C x_C = 0, f = f_int - f_ext + G^T Lambda, f_Lambda = G x. Both
/// masses diagonal; F's rows must not depend on C's dofs nor C's on F's (the blocks meet only
/// through the multipliers). One step of the integrator is one coarse step Delta t = m dt:
///
///   C: v_C' = v_C + Dt/2 a_C,  d += Dt v_C',  a_C^free = -M_C^-1 f_C(d, T_{n+1}),
///      v_C^free = v_C' + Dt/2 a_C^free;
///   F, j = 1..m: w' = w + dt/2 b,  q += dt w',  b^free = -M_F^-1 f_F(q, t_j),  w^free = w' + dt/2 b^free,
///      velocity continuity at t_j with the coarse velocity interpolated linearly and the
///      coarse link of the whole step taken with the current multiplier (Gravouil & Combescure's
///      interface operator H = dt/2 H_F + Dt/2 H_C at every fine step):
///        (dt/2 H_F + Dt/2 H_C) lambda_j = G_F w^free + G_C [(1 - j/m) v_C,n + (j/m) v_C^free],
///      b = b^free - M_F^-1 G_F^T lambda_j,  w = w^free - dt/2 M_F^-1 G_F^T lambda_j;
///   C: Lambda_{n+1} = lambda_m,  a_C = a_C^free - M_C^-1 G_C^T lambda_m,  v_C = v_C^free - Dt/2 M_C^-1 G_C^T lambda_m,
///
/// H_F = G_F M_F^-1 G_F^T, H_C = G_C M_C^-1 G_C^T (MultiplierCondensation). m = 1 is central
/// differences of the constrained system (G a = 0 at every step). The interface forces -G^T lambda
/// do the work W_Gamma = sum over the steps of each block of 1/2 (F_k + F_k+1) . (x_k+1 - x_k)
/// (the trapezoid the energy balance integrates loads with, which closes the central-difference
/// energy T + U - dt^2/8 a^T M a exactly for a linear block); its negative, the interface
/// dissipation, is 0 for m = 1 and reported through IntegratorEnergyAccount.
///
/// "Interface Scheme" = "Energy Conserving" replaces the fine interface problems by continuity of
/// the half-step velocities, G_F w_{j-1/2} = -G_C v_{n+1/2} (dt H_F lambda_{j-1} = G_F (w^- + dt/2
/// b^free) + G_C v_{n+1/2}), and computes lambda_m and Lambda_{n+1} together from the next half-step
/// continuity and equal interface impulses, dt (lambda_0/2 + ... + lambda_m/2) = Dt (Lambda_n +
/// Lambda_{n+1})/2: then W_Gamma = 0 exactly (takeEnergyConservingStep).
class MultiTimeStepStepper : public Stepper {
 public:
  explicit MultiTimeStepStepper(const Teuchos::ParameterList& p)
      : ratio_(getIntInRange(p, "Time Step Ratio", 1, 1000000)),
        fraction_(getPositive(p, "Critical Step Fraction")),
        stepPath_(parameterPath(p, "Time Step")),
        ratioPath_(parameterPath(p, "Time Step Ratio")) {
    conserving_ = p.get<std::string>("Interface Scheme") == "Energy Conserving";
    requireInRange(p, "Critical Step Fraction", fraction_, 0.0, 1.0, true);
  }

  void initialize(const StepperContext& context, SolutionState& state) override {
    name_ = context.name;
    model_ = context.model;
    space_ = model_->get_x_space();
    auto* structured = dynamic_cast<BlockStructuredModel*>(model_.get());
    std::vector<BlockStructuredModel::Block> blocks;
    if (structured) blocks = structured->blocksWithMultipliers();
    long long nLocalL = blocks.size() == 3 ? static_cast<long long>(blocks[2].indices.size()) : 0, nL = 0;
    Teuchos::reduceAll<int, long long>(*commOf(*state.x), Teuchos::REDUCE_SUM, nLocalL, Teuchos::outArg(nL));
    if (blocks.size() != 3 || nL == 0)
      throw InputError(name_ + " needs two blocks glued by Lagrange multipliers (Coupling -> Strategy = Arlequin "
                               "with Coupling -> Arlequin -> Enforcement = Lagrange Multipliers): allowed "
                               "strategies: Arlequin (Lagrange Multipliers). The Interface and Bridging Scale "
                               "strategies drive dofs of one module by the other (a shared node, ghost particles, "
                               "driven nodes), which leaves no interface force to carry two time steps; a penalty "
                               "is a stiff spring inside both critical steps (docs/theory/coupling.md, section 10)");
    fine_ = blocks[0].indices;
    coarse_ = blocks[1].indices;
    multipliers_ = blocks[2].indices;
    fineModel_ = blocks[0].model;
    coarseModel_ = blocks[1].model;
    history_ = dynamic_cast<HistoryDependentModel*>(model_.get());
    jump_ = std::make_unique<ForceJump>(*model_);
    account_ = dynamic_cast<IntegratorEnergyAccount*>(model_.get());

    x_ = Extract::getTpetraVector(state.x);
    v_ = Extract::getTpetraVector(state.v);
    a_ = Extract::getTpetraVector(state.a);
    const auto map = x_->getMap();
    for (auto* w : {&f_, &zero_, &y_, &g_, &lambda_, &lambdaLast_, &lambdaStart_, &sum_, &lastFine_, &prevFine_, &freeStart_, &gapF_, &gapC_, &force_, &vStart_, &vFree_, &aFree_, &minvF_,
                    &minvC_, &increment_})
      *w = rcp(new Vector(map));
    fThyra_ = thyraOf(f_, space_);
    zeroThyra_ = thyraOf(zero_, space_);

    in_ = model_->createInArgs();
    in_.set_p(0, context.loadFactor);
    in_.set_x(state.x);
    in_.set_x_dot(state.v);
    in_.set_x_dot_dot(zeroThyra_);
    in_.set_t(state.t);

    // Masses: diagonal in both blocks, positive.
    auto Mop = evaluateW(*model_, in_, 0.0, 0.0, 1.0);
    auto M = Teuchos::rcp_dynamic_cast<const CrsMatrix>(Extract::getConstTpetraOperator(Mop), true);
    checkBlocksOf(*M, true);
    Vector diag(map);
    M->getLocalDiagCopy(diag);
    {
      auto d = diag.getLocalViewHost(Tpetra::Access::ReadOnly);
      auto mf = minvF_->getLocalViewHost(Tpetra::Access::OverwriteAll);
      auto mc = minvC_->getLocalViewHost(Tpetra::Access::OverwriteAll);
      for (size_t i = 0; i < d.extent(0); ++i) mf(i, 0) = mc(i, 0) = 0.0;
      int bad = 0;
      for (LO i : fine_) bad |= !(d(i, 0) > 0.0), mf(i, 0) = 1.0 / d(i, 0);
      for (LO i : coarse_) bad |= !(d(i, 0) > 0.0), mc(i, 0) = 1.0 / d(i, 0);
      int anyBad = 0;
      Teuchos::reduceAll<int, int>(*map->getComm(), Teuchos::REDUCE_MAX, bad, Teuchos::outArg(anyBad));
      if (anyBad) throw RunError(name_ + ": a free dof of a block has no positive mass");
    }
    massDiagonal_ = rcp(new Vector(diag, Teuchos::Copy));
    // Stiffness: the blocks meet only through the multipliers; G from the multiplier rows.
    auto Kop = evaluateW(*model_, in_, 0.0, 1.0, 0.0);
    auto K = Teuchos::rcp_dynamic_cast<const CrsMatrix>(Extract::getConstTpetraOperator(Kop), true);
    checkBlocksOf(*K, false);
    condensation_ = std::make_unique<MultiplierCondensation>(*K, *minvF_, *minvC_, multipliers_);

    // Consistent start: a = a^free - M^-1 G^T lambda_0 with G a = 0 (as m = 1 keeps it).
    zeroMultipliers(*x_);
    a_->putScalar(0.0);
    freeAcceleration(*fineModel_, fine_, *minvF_, state.t, *a_);
    freeAcceleration(*coarseModel_, coarse_, *minvC_, state.t, *a_);
    freeStart_->assign(*a_);
    condensation_->gap(*a_, *g_);
    condensation_->solve(1.0, 1.0, *g_, *lambda_);
    applyLink(*lambda_, *a_);
    setMultipliers(*lambda_, *x_);
    lastFine_->assign(*lambda_);
    started_ = false;  // the first step makes the start consistent with its dt (startConsistently)
    // The total is the stepper's (saved with its state); the model only shows it.
    dissipation_ = 0.0;
    if (account_) account_->setIntegratorDissipation(dissipation_);
  }

  /// Measured on the coupled pulse (MultiTimeStep.ConvergesAtItsOrder): Gravouil-Combescure is
  /// first order (its interface dissipation), the energy-conserving scheme second.
  int order() const override { return conserving_ ? 2 : 1; }
  std::string layoutChangeLimitation() const override {
    return "the multi-time-step stepper cannot continue on a changed model yet: its start (the interface multipliers and the "
                   "interface dissipation so far) would be made anew";
  }
  bool canFail() const override { return false; }
  bool choosesTimeStep() const override { return true; }

  double proposeTimeStep(double requested, SolverStatistics& stats) override {
    critFine_ = blockCriticalStep(fine_);
    critCoarse_ = blockCriticalStep(coarse_);
    stats.criticalTimeStep = critFine_;
    std::ostringstream os;
    os << "LAPACK/Anasazi eigenvalue per block: particles " << critFine_ << " s, continuum " << critCoarse_
       << " s, Time Step Ratio " << ratio_;
    stats.criticalStepMethod = os.str();
    return requested > 0.0 ? requested : ratio_ * fraction_ * critFine_;
  }

  void checkTimeStep(double Dt) const override {
    const double dt = Dt / ratio_;
    std::ostringstream os;
    if (dt > critFine_) {
      os << name_ << ": the particles' step dt = " << stepPath_ << " / " << ratioPath_ << " = " << dt
         << " s exceeds their critical step dt_crit = " << critFine_ << " s (exact eigenvalue of the particle block): "
         << "allowed " << stepPath_ << " in (0, " << ratio_ * critFine_ << "] s for " << ratioPath_ << " = " << ratio_;
      throw InputError(os.str());
    }
    if (Dt > critCoarse_) {
      os << name_ << ": the continuum's step Delta t = " << stepPath_ << " = " << Dt
         << " s exceeds its critical step under central differences, dt_crit = " << critCoarse_
         << " s (exact eigenvalue of the continuum block): allowed " << stepPath_ << " in (0, " << critCoarse_
         << "] s, i.e. " << ratioPath_ << " <= " << std::max(1.0, std::floor(critCoarse_ / dt))
         << " at the particles' dt = " << dt << " s";
      throw InputError(os.str());
    }
  }

  StepResult takeStep(SolutionState& state, double Dt, double tNext) override {
    if (!started_) startConsistently(Dt);
    if (conserving_)
      takeEnergyConservingStep(state, Dt, tNext);
    else
      takeGravouilCombescureStep(state, Dt, tNext);
    if (account_) account_->setIntegratorDissipation(dissipation_);
    return {};
  }

  /// The first step of a run: lambda_0 = Lambda_0 such that the first half-step velocities are
  /// continuous, (dt/2 H_F + Dt/2 H_C) lambda_0 = G_F (w_0 + dt/2 b_0^free) + G_C (v_0 + Dt/2 a_0^free)
  /// (for m = 1 and G v_0 = 0 the condition G a_0 = 0 of initialize()).
  void startConsistently(double Dt) {
    const double dt = Dt / ratio_;
    y_->putScalar(0.0);
    copyBlock(fine_, *v_, *y_);
    copyBlock(coarse_, *v_, *y_);
    axpyBlock(fine_, 0.5 * dt, *freeStart_, *y_);
    axpyBlock(coarse_, 0.5 * Dt, *freeStart_, *y_);
    condensation_->gap(*y_, *g_);
    condensation_->solve(static_cast<double>(ratio_), 0.5 * dt, *g_, *lambda_);
    a_->assign(*freeStart_);
    applyLink(*lambda_, *a_);
    zeroMultipliers(*x_);
    setMultipliers(*lambda_, *x_);
    lastFine_->assign(*lambda_);
    started_ = true;
  }

  /// Energy conserving: continuity of the half-step velocities (the gap G_F q + G_C d(t) stays
  /// zero with d linear over the coarse step) and equal interface impulses (section 10).
  void takeEnergyConservingStep(SolutionState& state, double Dt, double tNext) {
    const double dt = Dt / ratio_, tn = state.t;
    gatherMultipliersInto(*x_, *lambdaStart_);  // Lambda_n
    zeroMultipliers(*x_);
    // Coarse: v_{n+1/2}, d_{n+1}, a^free_{n+1}.
    axpyBlock(coarse_, 0.5 * Dt, *a_, *v_);
    copyBlock(coarse_, *v_, *vStart_);  // v_{n+1/2}
    increment_->putScalar(0.0);
    axpyBlock(coarse_, Dt, *v_, *increment_);
    axpyBlock(coarse_, 1.0, *increment_, *x_);
    condensation_->gap(*increment_, *gapC_);
    aFree_->putScalar(0.0);
    freeAcceleration(*coarseModel_, coarse_, *minvC_, tNext, *aFree_);
    // Fine: lambda_0 is the last step's lambda_m (b_0, w_0 complete).
    lambdaLast_->assign(*lastFine_);
    sum_->update(0.5, *lastFine_, 0.0);  // acc = lambda_0 / 2 + lambda_1 + ... + lambda_{m-1}
    double dissipated = 0.0;
    for (int j = 1; j <= ratio_; ++j) {
      const double tj = j == ratio_ ? tNext : tn + j * dt;
      if (j >= 2) {
        // lambda_{j-1} from G_F w_{j-1/2} = -G_C v_{n+1/2}: dt H_F lambda = G_F (w^- + dt/2 b^free) + G_C v_{n+1/2}.
        y_->putScalar(0.0);
        copyBlock(fine_, *v_, *y_);
        axpyBlock(fine_, 0.5 * dt, *a_, *y_);
        copyBlock(coarse_, *vStart_, *y_);
        condensation_->gap(*y_, *g_);
        condensation_->solve(0.0, dt, *g_, *lambda_);
        condensation_->force(*lambda_, *force_);
        applyFineLink(dt);
        sum_->update(1.0, *lambda_, 1.0);
        lambdaLast_->update(1.0, *lambda_, 1.0);
        dissipated += 0.5 * gapF_->dot(*lambdaLast_);  // interval j-1
        lambdaLast_->assign(*lambda_);
        if (history_) history_->commitState();
      }
      axpyBlock(fine_, 0.5 * dt, *a_, *v_);  // w_{j-1/2}
      increment_->putScalar(0.0);
      axpyBlock(fine_, dt, *v_, *increment_);
      axpyBlock(fine_, 1.0, *increment_, *x_);
      condensation_->gap(*increment_, *gapF_);
      freeAcceleration(*fineModel_, fine_, *minvF_, tj, *a_);  // b^free_j
      axpyBlock(fine_, 0.5 * dt, *a_, *v_);                    // w^-_j
      closeOnLeftLimit(dt);
    }
    // lambda_m and Lambda_{n+1} together: the next half-step velocities continuous,
    //   dt H_F lambda_m + Dt H_C Lambda = G_F (w^-_m + dt/2 b^free_m) + G_C (v_{n+1/2} + Dt a^free),
    // and the impulses equal, dt (acc + lambda_m / 2) = Dt (Lambda_n + Lambda) / 2, i.e.
    // lambda_m = m Lambda + c, c = m Lambda_n - 2 acc:  Dt (H_F + H_C) Lambda = R - dt H_F c.
    y_->putScalar(0.0);
    copyBlock(fine_, *v_, *y_);
    axpyBlock(fine_, 0.5 * dt, *a_, *y_);
    copyBlock(coarse_, *vStart_, *y_);
    axpyBlock(coarse_, Dt, *aFree_, *y_);
    condensation_->gap(*y_, *g_);  // R
    prevFine_->assign(*lambdaLast_);  // lambda_{m-1}
    lambdaLast_->update(static_cast<double>(ratio_), *lambdaStart_, -2.0, *sum_, 0.0);  // c
    condensation_->force(*lambdaLast_, *force_);
    force_->elementWiseMultiply(1.0, *minvF_, *force_, 0.0);
    condensation_->gap(*force_, *y_);  // H_F c
    g_->update(-dt, *y_, 1.0);
    condensation_->solve(1.0, Dt, *g_, *lambda_);  // Lambda_{n+1}
    lambdaLast_->update(static_cast<double>(ratio_), *lambda_, 1.0);  // lambda_m = m Lambda + c
    condensation_->force(*lambdaLast_, *force_);
    applyFineLink(dt);
    // Interval m: 1/2 (lambda_{m-1} + lambda_m) . G_F (q_m - q_{m-1}).
    lastFine_->update(1.0, *lambdaLast_, 1.0, *prevFine_, 0.0);
    dissipated += 0.5 * gapF_->dot(*lastFine_);
    lastFine_->assign(*lambdaLast_);
    if (history_) history_->commitState();
    // Coarse link with Lambda_{n+1}: v_{n+1} = v_{n+1/2} + Dt/2 a_{n+1}.
    condensation_->force(*lambda_, *force_);
    copyBlock(coarse_, *vStart_, *vFree_);
    axpyBlock(coarse_, 0.5 * Dt, *aFree_, *vFree_);
    applyCoarseLink(Dt);
    lambdaStart_->update(1.0, *lambda_, 1.0);
    dissipated += 0.5 * gapC_->dot(*lambdaStart_);
    dissipation_ += dissipated;
    setMultipliers(*lambda_, *x_);
  }

  /// Gravouil-Combescure: velocity continuity at every fine step, Lambda_{n+1} = lambda_m.
  void takeGravouilCombescureStep(SolutionState& state, double Dt, double tNext) {
    const double dt = Dt / ratio_, tn = state.t;
    gatherMultipliersInto(*x_, *lambdaStart_);  // Lambda_n = lambda_m of the last step
    lambdaLast_->assign(*lambdaStart_);
    zeroMultipliers(*x_);
    // Coarse: half-step velocity, displacement, free acceleration at T_{n+1}.
    copyBlock(coarse_, *v_, *vStart_);
    axpyBlock(coarse_, 0.5 * Dt, *a_, *v_);
    increment_->putScalar(0.0);
    axpyBlock(coarse_, Dt, *v_, *increment_);
    axpyBlock(coarse_, 1.0, *increment_, *x_);
    condensation_->gap(*increment_, *gapC_);  // G_C (d_{n+1} - d_n)
    aFree_->putScalar(0.0);
    freeAcceleration(*coarseModel_, coarse_, *minvC_, tNext, *aFree_);
    copyBlock(coarse_, *v_, *vFree_);
    axpyBlock(coarse_, 0.5 * Dt, *aFree_, *vFree_);
    double dissipated = 0.0;
    for (int j = 1; j <= ratio_; ++j) {
      const double tj = j == ratio_ ? tNext : tn + j * dt;
      axpyBlock(fine_, 0.5 * dt, *a_, *v_);
      increment_->putScalar(0.0);
      axpyBlock(fine_, dt, *v_, *increment_);
      axpyBlock(fine_, 1.0, *increment_, *x_);
      condensation_->gap(*increment_, *gapF_);  // G_F (q_j - q_{j-1})
      freeAcceleration(*fineModel_, fine_, *minvF_, tj, *a_);
      axpyBlock(fine_, 0.5 * dt, *a_, *v_);  // w^free
      closeOnLeftLimit(dt);
      // y = [w^free; (1 - j/m) v_C,n + (j/m) v_C^free; 0]
      y_->putScalar(0.0);
      copyBlock(fine_, *v_, *y_);
      const double s = static_cast<double>(j) / ratio_;
      {
        auto y = y_->getLocalViewHost(Tpetra::Access::ReadWrite);
        auto v0 = vStart_->getLocalViewHost(Tpetra::Access::ReadOnly);
        auto v1 = vFree_->getLocalViewHost(Tpetra::Access::ReadOnly);
        for (LO i : coarse_) y(i, 0) = (1.0 - s) * v0(i, 0) + s * v1(i, 0);
      }
      condensation_->gap(*y_, *g_);
      // The coarse link of the whole step with lambda_j (H_C at weight m, GC's operator): the
      // weight j (continuity with the interpolated link) was measured to create energy (section 10).
      condensation_->solve(static_cast<double>(ratio_), 0.5 * dt, *g_, *lambda_);
      condensation_->force(*lambda_, *force_);
      applyFineLink(dt);
      // The interface force -G_F^T lambda on the particles did -1/2 (lambda_{j-1} + lambda_j) . G_F dq.
      lambdaLast_->update(1.0, *lambda_, 1.0);
      dissipated += 0.5 * gapF_->dot(*lambdaLast_);
      lambdaLast_->assign(*lambda_);
      if (history_ && j < ratio_) history_->commitState();
    }
    lastFine_->assign(*lambda_);
    // Coarse link with Lambda_{n+1} = lambda_m (force_ = G^T lambda_m).
    applyCoarseLink(Dt);
    // ... and -G_C^T Lambda on the continuum -1/2 (Lambda_n + Lambda_{n+1}) . G_C (d_{n+1} - d_n).
    lambdaStart_->update(1.0, *lambda_, 1.0);
    dissipated += 0.5 * gapC_->dot(*lambdaStart_);
    dissipation_ += dissipated;
    setMultipliers(*lambda_, *x_);  // the coarse multiplier, here the last fine one
  }

  void saveState(Checkpoint& checkpoint, const std::string& name) const override {
    checkpoint.setReal(name + ".interface_dissipation", dissipation_);
    std::vector<double> fine;
    {
      auto v = lastFine_->getLocalViewHost(Tpetra::Access::ReadOnly);
      for (LO i : multipliers_) fine.push_back(v(i, 0));
    }
    checkpoint.gather(name + ".fine_multipliers", *lastFine_->getMap()->getComm(), multiplierIds(), fine, 1);
  }
  void loadState(const Checkpoint& checkpoint, const std::string& name) override {
    dissipation_ = checkpoint.real(name + ".interface_dissipation");
    // The last particle step's multiplier (the state's x holds the continuum's).
    const std::vector<double> fine = checkpoint.scatter(name + ".fine_multipliers", multiplierIds(), 1);
    {
      auto v = lastFine_->getLocalViewHost(Tpetra::Access::ReadWrite);
      for (size_t i = 0; i < multipliers_.size(); ++i) v(multipliers_[i], 0) = fine[i];
    }
    started_ = true;
    if (account_) account_->setIntegratorDissipation(dissipation_);
  }

 private:
  /// Global ids of this rank's multipliers.
  std::vector<long long> multiplierIds() const {
    std::vector<long long> ids;
    for (LO i : multipliers_) ids.push_back(static_cast<long long>(x_->getMap()->getGlobalElement(i)));
    return ids;
  }

  static RCP<const Comm> commOf(const Thyra::VectorBase<double>& x) {
    return Extract::getConstTpetraVector(Teuchos::rcpFromRef(x))->getMap()->getComm();
  }

  /// The rows of each block must not reach the dofs of the other (M and K of a model whose
  /// modules meet only in the multipliers); a mass must be diagonal.
  void checkBlocksOf(const CrsMatrix& A, bool mass) const {
    const auto map = A.getRowMap();
    Vector maskF(map), maskC(map), yF(map), yC(map);
    {
      auto f = maskF.getLocalViewHost(Tpetra::Access::OverwriteAll);
      auto c = maskC.getLocalViewHost(Tpetra::Access::OverwriteAll);
      for (size_t i = 0; i < f.extent(0); ++i) f(i, 0) = c(i, 0) = 0.0;
      for (LO i : fine_) f(i, 0) = 1.0;
      for (LO i : coarse_) c(i, 0) = 1.0;
    }
    absoluteRowProduct(A, maskC, mass, yF);  // |A| 1_C: on F rows the F-C coupling
    absoluteRowProduct(A, maskF, mass, yC);
    int coupled = 0, offDiagonal = 0;
    {
      auto f = yF.getLocalViewHost(Tpetra::Access::ReadOnly);
      auto c = yC.getLocalViewHost(Tpetra::Access::ReadOnly);
      for (LO i : fine_) coupled |= f(i, 0) != 0.0;
      for (LO i : coarse_) coupled |= c(i, 0) != 0.0;
      if (mass) {
        for (LO i : fine_) offDiagonal |= c(i, 0) != 0.0;
        for (LO i : coarse_) offDiagonal |= f(i, 0) != 0.0;
      }
    }
    int flags[2] = {coupled, offDiagonal}, any[2] = {0, 0};
    Teuchos::reduceAll<int, int>(*map->getComm(), Teuchos::REDUCE_MAX, 2, flags, any);
    if (any[0])
      throw InputError(name_ + ": the particles' equations depend on the continuum's dofs (or the reverse) "
                               "other than through Lagrange multipliers; allowed: Coupling -> Strategy = Arlequin "
                               "with Enforcement = Lagrange Multipliers");
    if (any[1])
      throw InputError(name_ + " needs diagonal masses in both blocks (explicit steps without a mass solve): set "
                               "Micropolar Continuum -> Mass = Lumped; allowed: Lumped");
  }

  /// dt_crit of block \p block alone: 2 / omega_max of K x = omega^2 M x with the dofs of the
  /// other block and the multipliers held (their masses raised 1e30-fold, so their rows decouple).
  double blockCriticalStep(const std::vector<LO>& block) const {
    Vector pinned(*massDiagonal_, Teuchos::Copy);
    double local = 0.0, scale = 0.0;
    {
      auto d = massDiagonal_->getLocalViewHost(Tpetra::Access::ReadOnly);
      for (LO i : block) local = std::max(local, d(i, 0));
    }
    Teuchos::reduceAll<int, double>(*pinned.getMap()->getComm(), Teuchos::REDUCE_MAX, local, Teuchos::outArg(scale));
    {
      auto p = pinned.getLocalViewHost(Tpetra::Access::ReadWrite);
      std::vector<char> in(p.extent(0), 0);
      for (LO i : block) in[static_cast<size_t>(i)] = 1;
      for (size_t i = 0; i < p.extent(0); ++i)
        if (!in[i]) p(i, 0) = 1.0e30 * scale;
    }
    const auto pinnedThyra = thyraOf(rcp(new Vector(pinned, Teuchos::Copy)), space_);
    const double w2 = maxSquaredFrequency(*model_, in_, *pinnedThyra);
    return w2 > 0.0 ? 2.0 / std::sqrt(w2) : std::numeric_limits<double>::infinity();
  }

  /// A bond that broke at this particle step's state (ForceJump): its closing half kick takes the
  /// force's left limit, w -= dt/2 M_F^-1 (f^- - f^+) on the fine rows, while b keeps the right
  /// limit for the next step's opening kick, as CentralDifferenceStepper does (the particles are
  /// the only block whose cells can fail; the jump's other rows are zero).
  void closeOnLeftLimit(double dt) {
    if (!jump_->branched()) return;
    const auto J = jump_->tpetraJump()->getLocalViewHost(Tpetra::Access::ReadOnly);
    auto v = v_->getLocalViewHost(Tpetra::Access::ReadWrite);
    const auto mf = minvF_->getLocalViewHost(Tpetra::Access::ReadOnly);
    for (LO i : fine_) v(i, 0) -= 0.5 * dt * (mf(i, 0) * J(i, 0));
  }

  /// a (block rows) = -M^-1 f of \p blockModel at the current x, t (multipliers zero in x).
  void freeAcceleration(const Thyra::ModelEvaluator<double>& blockModel, const std::vector<LO>& block,
                        const Vector& minv, double t, Vector& a) {
    in_.set_t(t);
    auto out = blockModel.createOutArgs();
    out.set_f(fThyra_);
    blockModel.evalModel(in_, out);
    auto av = a.getLocalViewHost(Tpetra::Access::ReadWrite);
    auto fv = f_->getLocalViewHost(Tpetra::Access::ReadOnly);
    auto mv = minv.getLocalViewHost(Tpetra::Access::ReadOnly);
    for (LO i : block) av(i, 0) = -mv(i, 0) * fv(i, 0);
  }

  /// a -= M^-1 G^T lambda (both blocks), for the consistent initial acceleration.
  void applyLink(const Vector& lambda, Vector& a) {
    condensation_->force(lambda, *force_);
    auto av = a.getLocalViewHost(Tpetra::Access::ReadWrite);
    auto f = force_->getLocalViewHost(Tpetra::Access::ReadOnly);
    auto mf = minvF_->getLocalViewHost(Tpetra::Access::ReadOnly);
    auto mc = minvC_->getLocalViewHost(Tpetra::Access::ReadOnly);
    for (LO i : fine_) av(i, 0) -= mf(i, 0) * f(i, 0);
    for (LO i : coarse_) av(i, 0) -= mc(i, 0) * f(i, 0);
  }

  /// b = b^free - M_F^-1 G_F^T lambda_j, w = w^free - dt/2 M_F^-1 G_F^T lambda_j (force_ = G^T lambda_j).
  void applyFineLink(double dt) {
    auto a = a_->getLocalViewHost(Tpetra::Access::ReadWrite);
    auto v = v_->getLocalViewHost(Tpetra::Access::ReadWrite);
    auto f = force_->getLocalViewHost(Tpetra::Access::ReadOnly);
    auto mf = minvF_->getLocalViewHost(Tpetra::Access::ReadOnly);
    for (LO i : fine_) {
      const double link = mf(i, 0) * f(i, 0);
      a(i, 0) -= link;
      v(i, 0) -= 0.5 * dt * link;
    }
  }

  /// a_C = a^free - M_C^-1 G_C^T Lambda, v_C = v^free - Dt/2 M_C^-1 G_C^T Lambda (force_ = G^T Lambda,
  /// vFree_ = v^free).
  void applyCoarseLink(double Dt) {
    auto v = v_->getLocalViewHost(Tpetra::Access::ReadWrite);
    auto a = a_->getLocalViewHost(Tpetra::Access::ReadWrite);
    auto vf = vFree_->getLocalViewHost(Tpetra::Access::ReadOnly);
    auto af = aFree_->getLocalViewHost(Tpetra::Access::ReadOnly);
    auto f = force_->getLocalViewHost(Tpetra::Access::ReadOnly);
    auto mc = minvC_->getLocalViewHost(Tpetra::Access::ReadOnly);
    for (LO i : coarse_) {
      a(i, 0) = af(i, 0) - mc(i, 0) * f(i, 0);
      v(i, 0) = vf(i, 0) - 0.5 * Dt * mc(i, 0) * f(i, 0);
    }
  }

  static void copyBlock(const std::vector<LO>& block, const Vector& from, Vector& to) {
    auto s = from.getLocalViewHost(Tpetra::Access::ReadOnly);
    auto d = to.getLocalViewHost(Tpetra::Access::ReadWrite);
    for (LO i : block) d(i, 0) = s(i, 0);
  }
  static void axpyBlock(const std::vector<LO>& block, double alpha, const Vector& from, Vector& to) {
    auto s = from.getLocalViewHost(Tpetra::Access::ReadOnly);
    auto d = to.getLocalViewHost(Tpetra::Access::ReadWrite);
    for (LO i : block) d(i, 0) += alpha * s(i, 0);
  }
  void zeroMultipliers(Vector& x) const {
    auto d = x.getLocalViewHost(Tpetra::Access::ReadWrite);
    for (LO i : multipliers_) d(i, 0) = 0.0;
  }
  void setMultipliers(const Vector& lambda, Vector& x) const { copyBlock(multipliers_, lambda, x); }
  void gatherMultipliersInto(const Vector& x, Vector& lambda) const {
    lambda.putScalar(0.0);
    copyBlock(multipliers_, x, lambda);
  }

  int ratio_;
  double fraction_;
  std::string stepPath_, ratioPath_;
  Teuchos::RCP<Thyra::ModelEvaluator<double>> model_, fineModel_, coarseModel_;
  std::string name_;
  RCP<const Thyra::VectorSpaceBase<double>> space_;
  std::vector<LO> fine_, coarse_, multipliers_;
  HistoryDependentModel* history_ = nullptr;
  std::unique_ptr<ForceJump> jump_;  ///< f^- - f^+ where a bond broke at a particle step
  IntegratorEnergyAccount* account_ = nullptr;
  RCP<Vector> x_, v_, a_;
  RCP<Vector> f_, zero_, y_, g_, lambda_, lambdaLast_, lambdaStart_, sum_, lastFine_, prevFine_, freeStart_, gapF_, gapC_, force_, vStart_, vFree_, aFree_, minvF_, minvC_, increment_;
  RCP<Vector> massDiagonal_;
  RCP<Thyra::VectorBase<double>> fThyra_, zeroThyra_;
  Thyra::ModelEvaluatorBase::InArgs<double> in_;
  std::unique_ptr<MultiplierCondensation> condensation_;
  double critFine_ = 0.0, critCoarse_ = 0.0, dissipation_ = 0.0;
  bool conserving_ = true, started_ = false;
};

}  // namespace

void registerMultiTimeStepStepper(StepperRegistry& registry) {
  registry.add("Multi-Time-Step",
               "central differences with the particles at dt and the continuum at Time Step Ratio * dt, glued by "
               "Lagrange multipliers (Gravouil-Combescure: order 1; Energy Conserving: order 2)",
               validParameters,
               [](const Teuchos::ParameterList& p) -> std::unique_ptr<Stepper> {
                 return std::make_unique<MultiTimeStepStepper>(p);
               });
}

}  // namespace grainbridge::solvers
