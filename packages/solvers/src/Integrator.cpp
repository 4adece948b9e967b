#include "grainbridge/solvers/Integrator.hpp"

#include <algorithm>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "grainbridge/core/Checkpoint.hpp"
#include "grainbridge/core/Errors.hpp"

namespace grainbridge::solvers {

Integrator::Integrator(std::unique_ptr<Stepper> stepper, TimeStepControl control, Observe observe)
    : stepper_(std::move(stepper)), control_(std::move(control)), observe_(std::move(observe)) {
  if (stepper_->keepsPreviousState() && stepper_->canFail())
    throw std::logic_error("a stepper that keeps its previous state cannot be retried (canFail)");
}

Integrator::Integrator(std::unique_ptr<Stepper> stepper, TimeStepControl control,
                       std::function<void(const SolutionState&)> observe)
    : Integrator(std::move(stepper), std::move(control),
                 [observe = std::move(observe)](const SolutionState& s, const RateCheck&) { observe(s); }) {}

void Integrator::integrate(const StepperContext& context, SolutionState& state, SolverStatistics& stats) {
  StepperContext current = context;  // its model changes with the layout
  layoutChanges_ = 0;
  history_ = dynamic_cast<HistoryDependentModel*>(context.model.get());
  name_ = context.name;
  const double t0 = control_.initialTime();
  state.t = t0;
  state.step = 0;
  stats.steps = 0;
  stats.newtonIterations = 0;
  stats.maxNewtonIterations = 0;
  stats.retries = 0;
  stats.partitionedIterations = 0;
  stats.maxPartitionedIterations = 0;
  stepper_->initialize(context, state);

  double dt = 0.0;
  const long long n = control_.fit(stepper_->proposeTimeStep(control_.requestedStep(), stats), dt, name_);
  stepper_->checkTimeStep(dt);
  stats.timeStep = dt;
  long long first = 1;
  if (resume_) {
    first = resumeFrom(*resume_, dt, n, state, stats) + 1;
    resume_.reset();
  } else {
    observe_(state, RateCheck{});
  }

  for (long long k = first; k <= n; ++k) {
    const long long newtonBefore = stats.newtonIterations;
    const double tBefore = state.t;
    bool stepped = false;
    try {
      advance(state, dt, t0 + static_cast<double>(k) * dt, 0, stats);
      stepped = true;
      state.step = k;
      stats.steps = k;
      stats.finalTime = state.t;
      stats.maxNewtonIterations = std::max(stats.maxNewtonIterations, stats.newtonIterations - newtonBefore);
      observe_(state, lastCheck_);
    } catch (const Interrupted&) {
      throw;  // a stop after a whole step
    } catch (...) {
      handOverLastGood(state, stepped, tBefore, k - 1);
      throw;
    }
    if (changeLayout_ && k < n) changeTo(changeLayout_(state), current, state, dt);
  }
}

void Integrator::handOverLastGood(const SolutionState& state, bool stepped, double t, long long step) const {
  if (!lastGood_ || !stepper_->keepsPreviousState()) return;
  // The failure is what the run reports; a hook that fails too must not replace it.
  const auto give = [this](SolutionState s, double time, long long n) {
    s.t = time;
    s.step = n;
    try {
      lastGood_(s);
    } catch (...) {
    }
  };
  if (!stepped) {  // the stepper failed: it wrote nothing into the state it started from
    give(SolutionState{state.x, state.v, state.a}, t, step);
    return;
  }
  // The step was taken; its observation failed, before or after the observer took it.
  give(SolutionState{state.x, state.v, state.a}, state.t, step + 1);
  give(stepper_->previousState(), t, step);
}

long long Integrator::resumeFrom(const ResumePoint& resume, double dt, long long n, SolutionState& state,
                                 SolverStatistics& stats) {
  std::ostringstream os;
  os << std::setprecision(17);
  if (resume.stats.timeStep != dt) {
    os << name_ << ": the checkpoint was written with the time step " << resume.stats.timeStep
       << " s; this scene's is " << dt << " s (a restart continues on the same time grid: change neither "
       << "Time Step nor, when the step is fitted to it, Final Time)";
    throw InputError(os.str());
  }
  if (resume.state.step > n) {
    os << name_ << ": the checkpoint is of step " << resume.state.step << ", beyond this scene's " << n << " steps";
    throw InputError(os.str());
  }
  state.assign(resume.state);
  const SolverStatistics& r = resume.stats;
  stats.steps = r.steps;
  stats.newtonIterations = r.newtonIterations;
  stats.maxNewtonIterations = r.maxNewtonIterations;
  stats.retries = r.retries;
  stats.partitionedIterations = r.partitionedIterations;
  stats.maxPartitionedIterations = r.maxPartitionedIterations;
  stats.finalTime = r.finalTime;
  stats.lastResidualHistory = r.lastResidualHistory;
  if (resume.checkpoint) stepper_->loadState(*resume.checkpoint, "solver.stepper");
  if (resume.accepted) resume.accepted();
  return state.step;
}

void Integrator::setLayoutChange(ChangeLayout change) {
  if (change && !stepper_->layoutChangeLimitation().empty()) throw InputError(stepper_->layoutChangeLimitation());
  changeLayout_ = std::move(change);
}

void Integrator::changeTo(std::optional<LayoutChange> change, StepperContext& current, SolutionState& state,
                          double dt) {
  if (!change) return;
  if (change->model.is_null()) throw std::invalid_argument(name_ + ": a layout change without a model");
  current.model = change->model;
  history_ = dynamic_cast<HistoryDependentModel*>(current.model.get());
  const double t = state.t;
  const long long step = state.step;
  state = change->state;
  state.t = t;
  state.step = step;
  stepper_->initialize(current, state);
  // The step stays; the new layout may have another stability limit (releasing a dof can
  // lower dt_crit), so the stepper checks it again.
  SolverStatistics scratch;
  stepper_->proposeTimeStep(control_.requestedStep(), scratch);
  stepper_->checkTimeStep(dt);
  ++layoutChanges_;
  if (change->started) change->started(state);
}

void Integrator::advance(SolutionState& state, double dt, double tNext, int depth, SolverStatistics& stats) {
  // Only a stepper that can fail needs the copy to retry from.
  const bool mayRetry = depth < control_.maximumRetries();
  SolutionState start;
  if (mayRetry) start = state.clone();
  const StepResult result = stepper_->takeStep(state, dt, tNext);
  // The last step taken ends on the state observed next (a retried step: its last half).
  lastCheck_ = result.rates;
  stats.newtonIterations += result.newtonIterations;
  stats.partitionedIterations += result.partitionedIterations;
  stats.maxPartitionedIterations = std::max<long long>(stats.maxPartitionedIterations, result.partitionedIterations);
  if (!result.residualHistory.empty()) stats.lastResidualHistory = result.residualHistory;
  if (result.converged) {
    state.t = tNext;
    if (history_) history_->commitState();
    return;
  }
  if (history_) history_->restoreState();
  if (!mayRetry) {
    std::ostringstream os;
    if (!result.failure.empty()) {
      os << name_ << ", step " << state.step + 1;
      if (depth > 0) os << " after " << depth << " halvings of the step to dt = " << dt << " s";
      os << ": " << result.failure;
      throw RunError(os.str());
    }
    os << name_ << ": Newton did not converge in step " << state.step + 1 << " (t = " << tNext << ")";
    if (depth > 0) os << " after " << depth << " halvings of the step to dt = " << dt << " s";
    os << "; residual history:";
    for (double h : result.residualHistory) os << " " << h;
    if (!result.diagnosis.empty()) os << "; " << result.diagnosis;
    throw RunError(os.str());
  }
  state.assign(start);
  ++stats.retries;
  const double tHalf = state.t + 0.5 * dt;
  advance(state, 0.5 * dt, tHalf, depth + 1, stats);
  advance(state, 0.5 * dt, tNext, depth + 1, stats);
}

}  // namespace grainbridge::solvers
