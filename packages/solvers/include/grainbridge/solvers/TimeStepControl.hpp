#pragma once
/// \file TimeStepControl.hpp
/// \brief The time window and step of a transient run (Tempus' TimeStepControl, constant step).

#include <string>

#include <Teuchos_ParameterList.hpp>

namespace grainbridge::solvers {

/// \brief Initial Time, Final Time, Time Step, Maximum Steps and Maximum Retries of a transient
/// run, read from the scene's Piro -> <Solver Type> sublist.
///
/// The step is constant: the requested one (or the stepper's proposal) shrunk so that an integer
/// number of steps ends exactly at Final Time. A step that fails (Newton does not converge) is
/// retried from its start as two half steps, at most Maximum Retries halvings deep, so the output
/// times stay on the grid.
class TimeStepControl {
 public:
  /// Adds the control's entries to \p valid; \p defaultStep and \p stepDoc describe "Time Step"
  /// as the stepper reads it (0 = the stepper chooses, for explicit steppers); "Maximum Retries"
  /// only if \p retries (a stepper whose steps can fail).
  static void addValidParameters(Teuchos::ParameterList& valid, double defaultStep, const std::string& stepDoc,
                                 bool retries);

  /// Reads a validated list (InputError for a window or step out of range).
  TimeStepControl(const Teuchos::ParameterList& params, bool stepMayBeZero);

  double initialTime() const { return t0_; }
  double finalTime() const { return t1_; }
  double requestedStep() const { return dt_; }
  int maximumRetries() const { return retries_; }

  /// Number of steps of size <= \p dt that reach Final Time (at least 1) and the step that fits
  /// exactly; InputError naming "Maximum Steps" if there would be more.
  long long fit(double dt, double& fitted, const std::string& solver) const;

 private:
  double t0_, t1_, dt_;
  int maxSteps_, retries_;
  std::string maxStepsPath_;
};

}  // namespace grainbridge::solvers
