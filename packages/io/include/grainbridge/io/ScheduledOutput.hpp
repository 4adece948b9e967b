#pragma once
/// \file ScheduledOutput.hpp
/// \brief What ChainOutputObserver and CoupledOutputObserver share: the evaluation schedule, the
/// energy balance, the step counters and the handling of the last observed state at a stop, a
/// failure and the end of a run.

#include <optional>
#include <string>

#include "grainbridge/io/EnergyBalance.hpp"
#include "grainbridge/io/OutputSchedule.hpp"
#include "grainbridge/io/ResumableOutput.hpp"
#include "grainbridge/io/SecondOrderObserver.hpp"

namespace grainbridge::io {

/// \brief An output observer that evaluates its module(s) only at the states OutputSchedule
/// names. The last observed state may be one it skipped; it is evaluated when the run stops on a
/// signal (prepareStop()), when the solver hands it over (evaluateLastGood()), or at finish()
/// from the schedule's copy, and written then as the last step of every table.
class ScheduledOutput : public SecondOrderObserver, public ResumableOutput {
 public:
  /// Collective: writes the last observed step if the interval skipped it, and flushes the
  /// files; \p stopMessage is empty for a completed run, else why it stopped (see
  /// PointSetWriter::finish()).
  void finish(const std::string& stopMessage = {});

  /// The time of the run's last step (the solver's Final Time): that step is evaluated as it is
  /// observed. Without it (the default) the last step is evaluated at finish() from its kept
  /// copy. Every state that is not evaluated is copied either way, so that a run that fails
  /// within a step writes its last good state at finish(), unless the solver hands that state
  /// over (takeLastGoodFromSolver()).
  void setFinalTime(double t) { schedule_.setFinalTime(t); }

  void prepareStop(const Thyra::VectorBase<double>& x, const Thyra::VectorBase<double>& xDot,
                   const Thyra::VectorBase<double>& xDotDot, double t) override;
  void takeLastGoodFromSolver() override { schedule_.setCopiesSkipped(false); }
  void evaluateLastGood(const Thyra::VectorBase<double>& x, const Thyra::VectorBase<double>& xDot,
                        const Thyra::VectorBase<double>& xDotDot, double t) override;

  long long stepsObserved() const { return step_ + 1; }
  double externalWork() const { return balance_.externalWork(); }
  /// Largest |T + U - W_ext - (T + U - W_ext)_0| seen, relative to max(T + U) seen.
  double maxRelativeEnergyError() const { return balance_.maxRelativeError(); }

 protected:
  explicit ScheduledOutput(int interval) : schedule_(interval) {}

  /// Collective: evaluates the last observed state, not evaluated when observed, into the last
  /// fields and the balance (its W_ext is already accumulated).
  virtual void evaluateLast(const Thyra::VectorBase<double>& x, const Thyra::VectorBase<double>& xDot,
                            const Thyra::VectorBase<double>& xDotDot, double t) = 0;
  /// Collective: writes the last evaluated state (the last observed one) as step step_.
  virtual void writeLast() = 0;
  /// Collective: ends every file (\p stopMessage as for finish()).
  virtual void finishFiles(const std::string& stopMessage) = 0;

  /// The balance a checkpoint saves: as it stood before prepareStop() recorded the stop's state,
  /// if it did, so that the continued run's maxima are the uninterrupted run's.
  const EnergyBalance& balanceToSave() const { return resumeBalance_ ? *resumeBalance_ : balance_; }

  OutputSchedule schedule_;
  EnergyBalance balance_;
  long long step_ = -1, lastWritten_ = -1;  ///< the last observed and the last written step

 private:
  std::optional<EnergyBalance> resumeBalance_;
};

}  // namespace grainbridge::io
