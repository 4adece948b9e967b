#pragma once
/// \file OutputSchedule.hpp
/// \brief Which observed states an output observer evaluates (issue 16, point 2), and the copy of
/// the last state it did not evaluate.

#include <functional>
#include <limits>

#include <Thyra_VectorBase.hpp>

#include "grainbridge/core/Types.hpp"

namespace grainbridge::io {

/// \brief The evaluation schedule of ChainOutputObserver and CoupledOutputObserver.
///
/// An observer evaluates a module's fields and energies only at the states it must:
///  - every Output Interval steps (the written ones) and the first;
///  - the last step of the run (when the Final Time is known, setFinalTime());
///  - while a held dof moves: the reactions of held dofs enter W_ext only over an interval in
///    which a held dof moves, and the interval's work needs them at both ends;
///  - every step if setEvaluateEveryStep() (a run expected to blow up stops at its first
///    non-finite energy).
/// Every other state is kept as a copy (three vector copies, no evaluation) in case it is the last
/// good one: a run that fails within the next step writes it at its finish (exit 3 writes the
/// last good state). Not if the solver hands that state over itself (setCopiesSkipped(false):
/// ResumableOutput::takeLastGoodFromSolver, a stepper that keeps its previous state).
class OutputSchedule {
 public:
  explicit OutputSchedule(int interval) : interval_(interval < 1 ? 1 : interval) {}

  /// The time of the run's last step (the solver's Final Time); NaN (the default): not known.
  void setFinalTime(double t) { finalTime_ = t; }
  void setEvaluateEveryStep(bool every) { everyStep_ = every; }
  bool evaluatesEveryStep() const { return everyStep_; }
  /// Are skipped states copied (the default)? false: the solver hands the last good one over.
  void setCopiesSkipped(bool copies) { copies_ = copies; }

  /// Is \p step a written step (a multiple of the interval)?
  bool writes(long long step) const { return step % interval_ == 0; }

  /// Must the state of \p step, at \p t, be evaluated? \p previous is the time of the state
  /// before it (none for the first step, which is always evaluated); \p moves(t0, t1) says
  /// whether a held dof has another value at t1 than at t0 (ExternalWork::prescribedMotion()).
  bool mustEvaluate(long long step, double t, double previous, const std::function<bool(double, double)>& moves) const;

  /// The state of the step just observed was evaluated.
  void evaluated() {
    lastEvaluated_ = true;
    held_ = false;
  }
  /// The state (\p x, \p xDot, \p xDotDot, \p t) of the step just observed was not evaluated:
  /// it is kept (the vectors allocated once, then copied into), unless setCopiesSkipped(false).
  void skipped(const Thyra::VectorBase<double>& x, const Thyra::VectorBase<double>& xDot,
               const Thyra::VectorBase<double>& xDotDot, double t);
  /// Was the last observed state evaluated?
  bool lastEvaluated() const { return lastEvaluated_; }
  /// Does the schedule hold the last observed state (it was skipped)?
  bool holds() const { return held_; }
  const Thyra::VectorBase<double>& heldX() const { return *heldX_; }
  const Thyra::VectorBase<double>& heldXDot() const { return *heldV_; }
  const Thyra::VectorBase<double>& heldXDotDot() const { return *heldA_; }
  double heldTime() const { return heldT_; }

 private:
  int interval_;
  double finalTime_ = std::numeric_limits<double>::quiet_NaN();
  bool everyStep_ = false;
  bool copies_ = true;
  bool lastEvaluated_ = false, held_ = false;
  RCP<Thyra::VectorBase<double>> heldX_, heldV_, heldA_;
  double heldT_ = 0.0;
};

}  // namespace grainbridge::io
