#pragma once
/// \file TransientSolver.hpp
/// \brief Piro-style transient solver: a registered Stepper run by the Integrator.

#include <memory>
#include <string>
#include <vector>

#include <Thyra_LinearOpWithSolveFactoryBase.hpp>

#include "grainbridge/solvers/Integrator.hpp"
#include "grainbridge/solvers/PiroStyleSolver.hpp"

namespace grainbridge::solvers {

/// \brief Solver Type = any name of the StepperRegistry ("Central Difference", "Velocity Verlet",
/// "Newmark", "Trapezoid Rule", "Generalized Alpha"); its settings are the scene's
/// Piro -> <Solver Type> sublist (time window, step, retries and the stepper's own), the
/// implicit steppers' Newton solve takes Piro -> NOX and Piro -> Newton.
///
/// Like Piro's solvers it is a response-only model evaluator: parameter = load factor, response
/// = final state; evalModel runs the integration and calls the observer at every step.
class TransientSolver : public PiroStyleSolver {
 public:
  /// Validates \p params (InputError naming the parameter) and builds the stepper.
  /// \param partitioned the validated Piro -> Partitioned list when each step is solved
  ///   partitioned (StepperContext::partitioned; InputError if the stepper cannot), else null;
  ///   \p blocks what each block's model evaluates (statistics().partitionedBlocks).
  TransientSolver(const std::string& solverType, Teuchos::ParameterList& params,
                  const Teuchos::ParameterList& noxParams, const Teuchos::ParameterList& newtonParams,
                  const Teuchos::RCP<Thyra::ModelEvaluator<double>>& model,
                  const Teuchos::RCP<Thyra::LinearOpWithSolveFactoryBase<double>>& linearSolver,
                  const Teuchos::RCP<Piro::ObserverBase<double>>& observer,
                  std::shared_ptr<const Teuchos::ParameterList> partitioned = nullptr,
                  std::vector<std::string> blocks = {});

 public:
  /// The stepper's limitation (a partitioned solve that reuses earlier steps), or empty.
  std::string resumeLimitation() const override;
  bool handsOverLastGood() const override { return integrator_->handsOverLastGood(); }
  /// The stepper's own state (Stepper::saveState).
  void saveSolverState(Checkpoint& checkpoint) const override;
  void setResume(ResumePoint resume) override;
  void setLayoutChange(Integrator::ChangeLayout change) override { integrator_->setLayoutChange(std::move(change)); }
  /// The stepper's (Stepper::layoutChangeLimitation).
  std::string layoutChangeLimitation() const override { return integrator_->stepper().layoutChangeLimitation(); }

 private:
  void evalModelImpl(const Thyra::ModelEvaluatorBase::InArgs<double>& in,
                     const Thyra::ModelEvaluatorBase::OutArgs<double>& out) const override;

  StepperContext context_;
  std::unique_ptr<Integrator> integrator_;
};

}  // namespace grainbridge::solvers
