#pragma once
/// \file Integrator.hpp
/// \brief The time loop of every transient run (Tempus' IntegratorBasic): step control,
/// retries, the model's history state, observers and failure handling around one Stepper.

#include <functional>
#include <memory>
#include <optional>

#include "grainbridge/core/HistoryDependentModel.hpp"
#include "grainbridge/solvers/SolutionState.hpp"
#include "grainbridge/solvers/SolverStatistics.hpp"
#include "grainbridge/solvers/StepCheckpoint.hpp"
#include "grainbridge/solvers/Stepper.hpp"
#include "grainbridge/solvers/TimeStepControl.hpp"

namespace grainbridge::solvers {

/// \brief A new layout of the run: points that changed role, free <-> prescribed (the model of
/// MechanicsModelEvaluator::withConditions, the state from StateTransfer), or points and cells
/// added or removed, possibly on another partition (MechanicsModelEvaluator::withTopology,
/// TopologyTransfer): the new model and the state on its free dofs (t and step as they were). docs/architecture-state.md, "Changing the layout during a run".
struct LayoutChange {
  Teuchos::RCP<Thyra::ModelEvaluator<double>> model;
  SolutionState state;
  /// If given, called with the state the run continues from, once the stepper has been
  /// initialized on the new model (its x'' that of the new model's equations): an observer
  /// evaluates the new model there.
  std::function<void(const SolutionState&)> started;
};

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
  /// Observes a state; the RateCheck is the stepper's check of its rates (made = false at the
  /// initial state, after a resume or a retried step).
  using Observe = std::function<void(const SolutionState&, const RateCheck&)>;
  /// Called after every accepted (and observed) step; returns a LayoutChange to continue on
  /// another model, nothing to go on as before.
  using ChangeLayout = std::function<std::optional<LayoutChange>(const SolutionState&)>;
  /// Given the candidates for the last good state when a step fails (Stepper::keepsPreviousState).
  using LastGood = std::function<void(const SolutionState&)>;

  Integrator(std::unique_ptr<Stepper> stepper, TimeStepControl control, Observe observe);
  /// An observer that needs no rates check (tests, tools).
  Integrator(std::unique_ptr<Stepper> stepper, TimeStepControl control,
             std::function<void(const SolutionState&)> observe);

  /// Integrates from \p state (x_0, x'_0 set; x''_0 is computed) to Final Time; \p state ends
  /// at the final step. RunError if a step fails after its retries.
  void integrate(const StepperContext& context, SolutionState& state, SolverStatistics& stats);

  const Stepper& stepper() const { return *stepper_; }

  /// Installs (or, with an empty function, removes) the layout hook. After a change the stepper
  /// is initialized again on the new model (its x'' recomputed from the equations, the mass
  /// inverse and any factorization rebuilt), the step size is kept and checked against the new
  /// model's limit (checkTimeStep), and the run continues on the same time grid.
  /// InputError with the stepper's layoutChangeLimitation(), if it has one.
  void setLayoutChange(ChangeLayout change);
  /// The next integrate() continues from \p resume (a restart) instead of starting: the stepper
  /// is initialized on the model as usual (mass factorization, Newton solver), the step fitted
  /// and checked, then the state is the resume point's (x, x', x'' as checkpointed: no x'' is
  /// recomputed) and steps continue with step n + 1 on the same time grid. InputError if the
  /// fitted step is not bit-for-bit the checkpoint's or the checkpoint lies beyond Final Time.
  void setResume(ResumePoint resume) { resume_ = std::move(resume); }
  /// Layout changes made by the last integrate().
  int layoutChanges() const { return layoutChanges_; }
  /// Does a failing step hand over the last good state (the stepper keeps its previous state)?
  bool handsOverLastGood() const { return stepper_->keepsPreviousState(); }
  /// Installs the hook that is given, before the failure of a step goes on, the states that may
  /// be the last one observed whole: if the stepper failed, the state before the step; if the
  /// step's observation failed (a non-finite rate, an energy the balance refuses, a hook after
  /// the observer), the step's state, then the one before it. The observer tells them apart by
  /// their time. Only if handsOverLastGood(); not at a stop (Interrupted), after a whole step.
  void setLastGoodHook(LastGood hook) { lastGood_ = std::move(hook); }

 private:
  /// One step of size dt from \p state to \p tNext, retried as halves on failure (\p depth
  /// halvings so far).
  void advance(SolutionState& state, double dt, double tNext, int depth, SolverStatistics& stats);
  /// Takes \p resume's state and statistics after checking its step against \p dt and the \p n
  /// steps of the window; returns its step number.
  long long resumeFrom(const ResumePoint& resume, double dt, long long n, SolutionState& state,
                       SolverStatistics& stats);
  /// Continues on \p change's model and state, if there is a change.
  void changeTo(std::optional<LayoutChange> change, StepperContext& current, SolutionState& state, double dt);
  /// A step failed: gives the hook the candidates (setLastGoodHook; \p t and \p step those of
  /// the state before the step, \p stepped whether the stepper had taken it).
  void handOverLastGood(const SolutionState& state, bool stepped, double t, long long step) const;

  std::unique_ptr<Stepper> stepper_;
  TimeStepControl control_;
  Observe observe_;
  RateCheck lastCheck_;  ///< the rates check of the last step taken
  ChangeLayout changeLayout_;
  LastGood lastGood_;
  int layoutChanges_ = 0;
  std::optional<ResumePoint> resume_;
  HistoryDependentModel* history_ = nullptr;  ///< the model's, if it has history
  std::string name_;                           ///< the Solver Type, for messages
};

}  // namespace grainbridge::solvers
