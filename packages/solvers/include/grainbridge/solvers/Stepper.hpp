#pragma once
/// \file Stepper.hpp
/// \brief One time step of a second-order system M x'' + f_int(x, x') = f_ext(t), on Tempus'
/// lines: the stepper knows one step; the Integrator owns the time window, step control,
/// retries, observers and failure handling.

#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <Teuchos_ParameterList.hpp>
#include <Thyra_LinearOpWithSolveFactoryBase.hpp>
#include <Thyra_ModelEvaluator.hpp>

#include "grainbridge/solvers/SolutionState.hpp"
#include "grainbridge/solvers/SolverStatistics.hpp"

namespace grainbridge {
class Checkpoint;
}

namespace grainbridge::solvers {

/// \brief What a stepper works with: the second-order model f(x'', x', x, t; p) (free rows of
/// seed eqs. 2 / 20), its linear solver, the load factor, and the Newton settings of the scene.
struct StepperContext {
  Teuchos::RCP<Thyra::ModelEvaluator<double>> model;
  Teuchos::RCP<Thyra::LinearOpWithSolveFactoryBase<double>> linearSolver;
  Teuchos::RCP<const Thyra::VectorBase<double>> loadFactor;  ///< p0 of every evaluation
  Teuchos::ParameterList nox;     ///< the scene's Piro -> NOX (implicit steppers)
  Teuchos::ParameterList newton;  ///< the scene's Piro -> Newton (implicit steppers)
  std::string name;               ///< the Solver Type, for messages
  /// The scene's Piro -> Partitioned (validated) when Piro -> Solution = Partitioned: the step
  /// equation is solved block-iteratively on the model's BlockStructuredModel blocks; null:
  /// monolithically (NOX).
  std::shared_ptr<const Teuchos::ParameterList> partitioned;
};

/// \brief A stepper's own check that the rates x' and x'' it computed are finite, made in the
/// pass that computed them (the fused explicit step): the solver then makes no scan of its own,
/// only the reduction that agrees on the first bad dof (PiroStyleSolver::observe).
struct RateCheck {
  bool made = false;  ///< false: the solver scans x' and x'' itself
  /// Local index (in the free map) of the first non-finite entry of x' and of x'' on this rank,
  /// or -1 (FirstNonFinite::kNone).
  int velocity = -1, acceleration = -1;
};

/// \brief The outcome of one step.
struct StepResult {
  bool converged = true;              ///< false: the integrator restores the state and retries
  int newtonIterations = 0;           ///< implicit steppers
  std::vector<double> residualHistory;  ///< ||f|| before and after each Newton (or outer) iteration
  int partitionedIterations = 0;      ///< outer iterations of a partitioned step solve
  std::string failure;                ///< why a step did not converge, when the stepper knows more
  std::string diagnosis;              ///< a failed Newton step: round-off or the solver as the limit
  RateCheck rates;                    ///< the stepper's check of the new x', x'' (if it made one)
};

/// \brief A one-step method for the second-order model of a StepperContext.
///
/// A new stepper is one file: a class deriving from Stepper, its valid parameters, and a
/// register<Name>Stepper(StepperRegistry&) function listed once in StepperRegistry.cpp
/// (docs/architecture.md, "How to add a stepper").
class Stepper {
 public:
  virtual ~Stepper() = default;

  /// Temporal order of accuracy of x (and x') for smooth solutions; the order tests check it.
  virtual int order() const = 0;

  /// Prepares the stepper (mass factorization, Newton solver) and makes \p state consistent:
  /// x''_0 from M x''_0 = -f(x''= 0, x'_0, x_0, t_0).
  virtual void initialize(const StepperContext& context, SolutionState& state) = 0;

  /// The step to use before the time window is fitted, from the scene's "Time Step"
  /// (\p requested, 0 when the stepper may choose). Default: \p requested.
  virtual double proposeTimeStep(double requested, SolverStatistics& /*stats*/) { return requested; }
  /// Refuses (InputError) a fitted step the stepper cannot take (an explicit step above its
  /// stability limit). Default: every step is admissible.
  virtual void checkTimeStep(double /*dt*/) const {}
  /// May "Time Step" be 0, meaning that proposeTimeStep chooses it (explicit steppers)?
  virtual bool choosesTimeStep() const { return false; }
  /// Can takeStep fail (return converged = false)? Only then is "Maximum Retries" a parameter.
  virtual bool canFail() const { return true; }
  /// Can the step equation be solved partitioned (StepperContext::partitioned)? Implicit
  /// steppers with a nonlinear solve per step.
  virtual bool solvesPartitioned() const { return false; }
  /// Does a step solve a linear system with the model's W (Newton on the step equation)? Then
  /// the solver factory chooses the scene's linear solver for W's structure (a saddle point).
  virtual bool solvesWithJacobian() const { return false; }

  /// Advances \p state's x, x', x'' from t_n = state.t to \p tNext = t_n + dt (tNext is the
  /// integrator's grid time, so that a step ends on the grid without round-off drift; the
  /// integrator advances state.t and the step counter): in place, or, if keepsPreviousState(),
  /// into vectors of the stepper's own that are then swapped into \p state. A step that fails
  /// returns converged = false; its state is then discarded by the integrator.
  virtual StepResult takeStep(SolutionState& state, double dt, double tNext) = 0;

  /// \name The state before the last step
  /// A stepper that keeps it writes each new state into a second set of vectors and swaps the
  /// two sets (ping-pong): a step costs no copy, the vectors a step starts from are only read,
  /// and the last state observed before a failing step is still whole, whether the step fails in
  /// takeStep (\p state is then untouched) or after it (previousState()). The Integrator hands
  /// that state to whoever asked (Integrator::setLastGoodHook), so an output that skips states
  /// need not copy each one in case it is the last good one (io::OutputSchedule). Such a stepper
  /// cannot fail (canFail() false): a retried step would swap the sets twice.
  //@{
  virtual bool keepsPreviousState() const { return false; }
  /// x, x', x'' before the last takeStep() (t and step are the integrator's); only if
  /// keepsPreviousState(). Default: std::logic_error.
  virtual SolutionState previousState() const {
    throw std::logic_error("previousState() of a stepper that does not keep its previous state");
  }
  //@}

  /// \name Checkpoints
  /// A one-step method's state is the SolutionState; a stepper that carries more from step to
  /// step (the partitioned solve's convergence scale) saves it here and reads it back after
  /// initialize() on a restart.
  //@{
  virtual void saveState(Checkpoint& /*checkpoint*/, const std::string& /*name*/) const {}
  virtual void loadState(const Checkpoint& /*checkpoint*/, const std::string& /*name*/) {}
  /// Why a run of this stepper cannot be checkpointed, or empty if it can.
  virtual std::string checkpointLimitation() const { return {}; }
  //@}

  /// Why this stepper cannot continue on another model mid-run (Integrator::setLayoutChange:
  /// initialize() there starts it afresh, so a stepper that carries energy or multipliers from
  /// step to step would lose them), or empty if it can.
  virtual std::string layoutChangeLimitation() const { return {}; }
};

}  // namespace grainbridge::solvers
