#pragma once
/// \file Integrator.hpp
/// \brief The time loop of every transient run (Tempus' IntegratorBasic): step control,
/// retries, the model's history state, observers and failure handling around one Stepper.

#include <functional>
#include <memory>

#include "grainbridge/core/HistoryDependentModel.hpp"
#include "grainbridge/solvers/SolutionState.hpp"
#include "grainbridge/solvers/SolverStatistics.hpp"
#include "grainbridge/solvers/Stepper.hpp"
#include "grainbridge/solvers/TimeStepControl.hpp"

namespace grainbridge::solvers {

/// \brief Runs a Stepper over a TimeStepControl's window.
///
///   initialize the stepper (consistent x''_0); dt = fit(stepper's proposal); check it;
///   observe step 0; for n = 1..N: take the step (a failed step is restored and retried as two
///   half steps, Maximum Retries deep); commit the model's history; observe.
///
/// A model with history variables (HistoryDependentModel) has its trial state committed after
/// every accepted step and restored before every retry. Observing is a callback so that the
/// solver around the integrator decides what an observation is (PiroStyleSolver::observe).
class Integrator {
 public:
  using Observe = std::function<void(const SolutionState&)>;

  Integrator(std::unique_ptr<Stepper> stepper, TimeStepControl control, Observe observe);

  /// Integrates from \p state (x_0, x'_0 set; x''_0 is computed) to Final Time; \p state ends
  /// at the final step. RunError if a step fails after its retries.
  void integrate(const StepperContext& context, SolutionState& state, SolverStatistics& stats);

  const Stepper& stepper() const { return *stepper_; }

 private:
  /// One step of size dt from \p state to \p tNext, retried as halves on failure (\p depth
  /// halvings so far).
  void advance(SolutionState& state, double dt, double tNext, int depth, SolverStatistics& stats);

  std::unique_ptr<Stepper> stepper_;
  TimeStepControl control_;
  Observe observe_;
  HistoryDependentModel* history_ = nullptr;  ///< the model's, if it has history
  std::string name_;                           ///< the Solver Type, for messages
};

}  // namespace grainbridge::solvers
