#pragma once
/// \file PiroStyleSolver.hpp
/// \brief Common base of grainbridge's own solvers, shaped like Piro's.

#include <functional>

#include <Piro_ObserverBase.hpp>
#include <Teuchos_ParameterList.hpp>
#include <Thyra_ResponseOnlyModelEvaluatorBase.hpp>

#include "grainbridge/solvers/Integrator.hpp"
#include "grainbridge/solvers/SolverStatistics.hpp"
#include "grainbridge/solvers/StepCheckpoint.hpp"
#include "grainbridge/solvers/Stepper.hpp"

namespace grainbridge::solvers {

/// \brief A solver is itself a response-only model evaluator (as in Piro): its one parameter is
/// the load factor of the underlying model, its one response (g0) the final state x.
/// evalModel runs the whole solve and calls the Piro observer on every step with (x, x', x'', t).
class PiroStyleSolver : public Thyra::ResponseOnlyModelEvaluatorBase<double> {
 public:
  PiroStyleSolver(const Teuchos::RCP<Thyra::ModelEvaluator<double>>& model,
                  const Teuchos::RCP<Piro::ObserverBase<double>>& observer, std::string name);

  Teuchos::RCP<const Thyra::VectorSpaceBase<double>> get_p_space(int l) const override;
  Teuchos::RCP<const Thyra::VectorSpaceBase<double>> get_g_space(int j) const override;
  Thyra::ModelEvaluatorBase::InArgs<double> getNominalValues() const override;
  Thyra::ModelEvaluatorBase::InArgs<double> createInArgs() const override;

  /// What the last evalModel did.
  const SolverStatistics& statistics() const { return stats_; }
  const Teuchos::RCP<Thyra::ModelEvaluator<double>>& model() const { return model_; }
  /// Installs a hook called at the end of every observed step, after the observer and before a
  /// requested stop (a checkpoint is written there). Only transient solvers pass a step end that
  /// can be resumed (acceptsResume()).
  void setStepEndHook(StepEndHook hook) { stepEnd_ = std::move(hook); }
  /// Given (x, x', x'', t) of a state that may be the last one observed whole: the final state of
  /// a run, or, when a step fails, the candidates of Integrator::setLastGoodHook (the observer
  /// picks the one it observed last by its time).
  using LastGoodHook = std::function<void(const Thyra::VectorBase<double>&, const Thyra::VectorBase<double>&,
                                          const Thyra::VectorBase<double>&, double)>;
  /// Installs it; called only if handsOverLastGood().
  void setLastGoodHook(LastGoodHook hook) { lastGood_ = std::move(hook); }
  /// Does a failing step hand over the last good state, so that an observer need not keep a copy
  /// of each state it skips? Default: no (the solver updates its state in place).
  virtual bool handsOverLastGood() const { return false; }
  /// Can a run of this solver continue from a checkpoint (setResume())?
  bool acceptsResume() const { return resumeLimitation().empty(); }
  /// Why it cannot, or empty. Default: only the transient steppers can.
  virtual std::string resumeLimitation() const {
    return "solver \"" + stats_.solver + "\" cannot continue from a checkpoint (only the transient steppers can)";
  }
  /// What the solver itself carries from step to step besides the state (a stepper's own state),
  /// into records solver.* of a checkpoint. Default: nothing.
  virtual void saveSolverState(Checkpoint& /*checkpoint*/) const {}
  /// Continues the next evalModel from \p resume (a restart) instead of the nominal state.
  /// Default: std::logic_error (only solvers that acceptsResume()).
  virtual void setResume(ResumePoint resume);
  /// Installs a hook that may continue the run on another model after any step but the last
  /// (Integrator::setLayoutChange: a DE window that grows). The final state g0 is then the last
  /// model's, so it is not offered after a change. InputError with layoutChangeLimitation() if
  /// there is one.
  virtual void setLayoutChange(Integrator::ChangeLayout change);
  /// Why a run of this solver cannot continue on another model, or empty. Default: only the
  /// transient steppers can.
  virtual std::string layoutChangeLimitation() const;

 protected:
  /// The load factor to evaluate the model with: the solver's p0 if given, else the model's.
  Teuchos::RCP<const Thyra::VectorBase<double>> loadFactor(
      const Thyra::ModelEvaluatorBase::InArgs<double>& in) const;
  /// Copies the final state into g0 if it was requested.
  void returnFinalState(const Thyra::ModelEvaluatorBase::OutArgs<double>& out,
                        const Thyra::VectorBase<double>& x) const;
  /// Passes a state to the observer after checking that x' and x'' are finite (RunError naming
  /// the first non-finite free dof otherwise: of x' if any, else of x''; one reduction for both),
  /// with the scan of \p check when the stepper made it in its own pass, else with a scan of
  /// both vectors; a state that fails, here or in the observer,
  /// takes its step back out of statistics().steps. Then, collectively, Interrupted if any rank
  /// received SIGINT / SIGTERM (StopRequest): the run stops after this step on every rank.
  void observe(const Thyra::VectorBase<double>& x, const Thyra::VectorBase<double>& v,
               const Thyra::VectorBase<double>& a, double t, const RateCheck* check = nullptr) const;
  /// Records a converged Newton solve of step \p step at time \p t in the statistics.
  void recordNewtonStep(long long step, double t, const class NewtonLog& log) const;

  Teuchos::RCP<Thyra::ModelEvaluator<double>> model_;
  Teuchos::RCP<Piro::ObserverBase<double>> observer_;
  mutable SolverStatistics stats_;
  StepEndHook stepEnd_;
  LastGoodHook lastGood_;

 private:
  void checkedObserve(const Thyra::VectorBase<double>& x, const Thyra::VectorBase<double>& v,
                      const Thyra::VectorBase<double>& a, double t, const RateCheck* check) const;

 private:
  Thyra::ModelEvaluatorBase::OutArgs<double> createOutArgsImpl() const override;
};

/// W = alpha df/dx' + beta df/dx + xddCoeff df/dx'' of \p model at \p point, in a new W_op.
Teuchos::RCP<Thyra::LinearOpBase<double>> evaluateW(
    const Thyra::ModelEvaluator<double>& model, const Thyra::ModelEvaluatorBase::InArgs<double>& point,
    double alpha, double beta, double xddCoeff);

/// A solver that keeps the state before each step (a ping-pong stepper) gives \p outputs (an
/// io::ResumableOutput: takeLastGoodFromSolver(), evaluateLastGood()) the last state observed
/// whole when the run ends or a step fails, so that they copy none of the states they skip
/// (io::OutputSchedule). Nothing for any other solver. \p outputs must outlive the solve.
template <class Outputs>
void connectLastGood(PiroStyleSolver& solver, Outputs& outputs) {
  if (!solver.handsOverLastGood()) return;
  outputs.takeLastGoodFromSolver();
  solver.setLastGoodHook([&outputs](const Thyra::VectorBase<double>& x, const Thyra::VectorBase<double>& v,
                                    const Thyra::VectorBase<double>& a, double t) { outputs.evaluateLastGood(x, v, a, t); });
}

}  // namespace grainbridge::solvers
