#pragma once
/// \file StateTransfer.hpp
/// \brief Moves a state of one model's free dofs onto the free dofs of the same chain with
/// another free / prescribed split (a role change of points during a run).

#include <Teuchos_RCP.hpp>
#include <Thyra_VectorBase.hpp>

#include "grainbridge/core/MechanicsModelEvaluator.hpp"

namespace grainbridge {

/// \brief Maps x, x' or x'' of the free dofs of \p from onto the free dofs of \p to, two models
/// of the same ChainTopology (MechanicsModelEvaluator::withConditions) that differ only in their
/// boundary conditions.
///
/// The all-dof numbering (point, component) does not depend on the split, so the transfer goes
/// through it: the old field is completed on the owned all-dof map with the old prescribed
/// values (MechanicsModelEvaluator::allDofValues at the change time) and restricted to the new
/// free dofs (DofSplit::gatherFree). Hence
///  - a dof free in both keeps its value;
///  - a dof that becomes free takes the value (rate, acceleration) its old condition prescribed
///    at the change time;
///  - a dof that becomes prescribed is not part of the new state: the new model takes its value
///    from its new condition; jump() reports the largest |new prescribed - old value| (0 for a
///    point clamped where it stands, at rest).
/// Both splits respect the same ownership, so every step is local to a rank; only jump() is
/// reduced over the ranks.
class StateTransfer {
 public:
  /// InputError-free: std::invalid_argument if the models do not share their all-dof map.
  StateTransfer(const MechanicsModelEvaluator& from, const MechanicsModelEvaluator& to);

  /// The field \p fromFree (derivative 0, 1, 2: x, x', x'') of the old model's free dofs, at
  /// time \p t and load factor \p lambda, as a new vector of the new model's x space. If
  /// \p jump is given it receives, on every rank, max |new all-dof value - old all-dof value|
  /// over all dofs (nonzero only on dofs that became prescribed with another value).
  Teuchos::RCP<Thyra::VectorBase<double>> transfer(const Thyra::VectorBase<double>& fromFree,
                                                   double t, double lambda, int derivative,
                                                   double* jump = nullptr) const;

 private:
  const MechanicsModelEvaluator& from_;
  const MechanicsModelEvaluator& to_;
};

}  // namespace grainbridge
