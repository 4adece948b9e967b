#include "grainbridge/solvers/TransientSolver.hpp"

#include <stdexcept>
#include <utility>

#include "grainbridge/core/Errors.hpp"
#include "grainbridge/core/ParameterChecks.hpp"
#include "grainbridge/solvers/BlockIterativeSolver.hpp"
#include "grainbridge/solvers/StepperRegistry.hpp"

namespace grainbridge::solvers {

TransientSolver::TransientSolver(const std::string& solverType, Teuchos::ParameterList& params,
                                 const Teuchos::ParameterList& noxParams, const Teuchos::ParameterList& newtonParams,
                                 const Teuchos::RCP<Thyra::ModelEvaluator<double>>& model,
                                 const Teuchos::RCP<Thyra::LinearOpWithSolveFactoryBase<double>>& linearSolver,
                                 const Teuchos::RCP<Piro::ObserverBase<double>>& observer,
                                 std::shared_ptr<const Teuchos::ParameterList> partitioned,
                                 std::vector<std::string> blocks)
    : PiroStyleSolver(model, observer, solverType) {
  const auto& entry = stepperRegistry().at(solverType, "Piro->Solver Type");
  validateAndSetDefaults(params, *entry.validParameters());
  auto stepper = entry.create(params);
  if (partitioned && !stepper->solvesPartitioned())
    throw InputError("Piro->Solution = Partitioned: Solver Type \"" + solverType +
                     "\" has no nonlinear solve per step to partition (explicit); use NOX or an implicit "
                     "stepper (Newmark, Trapezoid Rule, Generalized Alpha), or Solution = Monolithic");
  if (partitioned) {
    stats_.origin = "grainbridge (" + BlockIterativeSolver::describe(*partitioned) + " per step)";
    stats_.partitionedBlocks = std::move(blocks);
  }
  TimeStepControl control(params, stepper->choosesTimeStep());
  // A step the scene fixes is checked against Maximum Steps before anything runs.
  if (!stepper->choosesTimeStep()) {
    double dt = 0.0;
    control.fit(control.requestedStep(), dt, solverType);
  }
  context_.model = model;
  context_.linearSolver = linearSolver;
  context_.nox = noxParams;
  context_.newton = newtonParams;
  context_.name = solverType;
  context_.partitioned = std::move(partitioned);
  integrator_ = std::make_unique<Integrator>(std::move(stepper), std::move(control), [this](const SolutionState& s, const RateCheck& check) {
    observe(*s.x, *s.v, *s.a, s.t, check.made ? &check : nullptr);
  });
  integrator_->setLastGoodHook([this](const SolutionState& s) {
    if (lastGood_) lastGood_(*s.x, *s.v, *s.a, s.t);
  });
}

std::string TransientSolver::resumeLimitation() const { return integrator_->stepper().checkpointLimitation(); }

void TransientSolver::saveSolverState(Checkpoint& checkpoint) const {
  integrator_->stepper().saveState(checkpoint, "solver.stepper");
}

void TransientSolver::setResume(ResumePoint resume) { integrator_->setResume(std::move(resume)); }

void TransientSolver::evalModelImpl(const Thyra::ModelEvaluatorBase::InArgs<double>& inArgs,
                                    const Thyra::ModelEvaluatorBase::OutArgs<double>& outArgs) const {
  StepperContext context = context_;
  context.loadFactor = loadFactor(inArgs);
  SolutionState state = SolutionState::nominal(*model_);
  integrator_->integrate(context, state, stats_);
  // The last state is whole: an observer that skipped it evaluates it (it is usually the last
  // step, which it evaluated as it saw it).
  if (lastGood_ && handsOverLastGood()) lastGood_(*state.x, *state.v, *state.a, state.t);
  if (integrator_->layoutChanges() > 0) {
    // g0 lives on the first model's space; the last state is another model's.
    if (outArgs.Ng() > 0 && nonnull(outArgs.get_g(0)))
      throw std::logic_error(stats_.solver + ": the final state g0 is not offered after a change of model");
    return;
  }
  returnFinalState(outArgs, *state.x);
}

}  // namespace grainbridge::solvers
