#pragma once
/// \file ProgressObserver.hpp
/// \brief A progress line for long runs: wraps the run's output observer.

#include <chrono>
#include <iosfwd>

#include <Piro_ObserverBase.hpp>

#include "grainbridge/io/SecondOrderObserver.hpp"

namespace grainbridge::io {

/// \brief Forwards every observation to the wrapped observer, then reports progress on \p os:
/// on a terminal one line rewritten in place ("step N  t = ...  45 %  1.2 s elapsed, ~1.5 s
/// left"), else a plain log line at every further tenth of the run. The time left is extrapolated from the
/// elapsed wall time and the fraction t / finalTime.
class ProgressObserver : public SecondOrderObserver {
 public:
  ProgressObserver(Teuchos::RCP<Piro::ObserverBase<double>> inner, double finalTime, std::ostream& os,
                   bool terminal);

  /// The end time the progress is measured against (e.g. once the solver has validated its
  /// parameters and so knows it).
  void setFinalTime(double finalTime) { finalTime_ = finalTime; }
  /// Ends the terminal line (call once the run is over).
  void finish();

 private:
  void observeState(const Thyra::VectorBase<double>& x, const Thyra::VectorBase<double>& xDot,
                    const Thyra::VectorBase<double>& xDotDot, double t) override;
  void report(double t);

  Teuchos::RCP<Piro::ObserverBase<double>> inner_;
  double finalTime_;
  std::ostream& os_;
  bool terminal_;
  long long step_ = -1;
  int lastTenth_ = -1;  ///< plain mode: the last tenth of the run logged
  bool lineOpen_ = false;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace grainbridge::io
