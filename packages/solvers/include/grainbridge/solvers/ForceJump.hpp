#pragma once
/// \file ForceJump.hpp
/// \brief The jump f^- - f^+ of a model's residual at the state of its last evaluation, for the
/// explicit steppers' closing half kick (BranchingResidual; docs/theory/dem-bonds.md, 6.4).

#include <Teuchos_RCP.hpp>
#include <Thyra_ModelEvaluator.hpp>

#include "grainbridge/core/BranchingResidual.hpp"
#include "grainbridge/core/Types.hpp"

namespace grainbridge::solvers {

/// \brief Asks a model whether its last evaluation moved a cell to another branch (a bond
/// broke) and, if so, for f^- - f^+ there.
///
/// An explicit step in velocity-Verlet form closes with v_{n+1} = v_{n+1/2} + dt/2 a^-_{n+1} and
/// opens the next with a^+_{n+1}: a^- = a^+ - M^-1 (f^- - f^+). CentralDifferenceStepper applies it
/// to every dof, MultiTimeStepStepper to the fine block after each particle step. A model
/// without BranchingResidual never branches; one that has it agrees on the flag in its
/// evaluation's own reduction, so a step without a break costs no communication here.
class ForceJump {
 public:
  /// \p model is the one the stepper evaluates (its f space holds the jump).
  explicit ForceJump(const Thyra::ModelEvaluator<double>& model);

  /// Collective when true: did the last evaluation branch? If so, jump() holds f^- - f^+ of it.
  /// Call it after every evaluation that closes a step, before the model is evaluated again.
  bool branched();
  /// f^- - f^+ of the last evaluation that branched, a member of the model's f space.
  const Thyra::VectorBase<double>& jump() const { return *jump_; }
  /// The same values as a Tpetra vector (the model's f space is Tpetra for grainbridge models).
  Teuchos::RCP<const Vector> tpetraJump() const;

 private:
  const Thyra::ModelEvaluator<double>& model_;
  const BranchingResidual* branching_;  ///< the model's, or null
  Teuchos::RCP<Thyra::VectorBase<double>> jump_;
};

}  // namespace grainbridge::solvers
