#pragma once
/// \file BranchingResidual.hpp
/// \brief A model whose residual jumps where a cell changes branch (a DE bond breaks): the two
/// one-sided limits an explicit step needs at the state of the jump.

#include <Thyra_VectorBase.hpp>

namespace grainbridge {

/// \brief Implemented by the model evaluators of grainbridge next to Thyra::ModelEvaluator.
///
/// A cell with a failure variable (CellKernel::failureVariable()) responds on one branch of its
/// law up to the state at which it fails and on another from there on: a glued bond's force
/// F_bond(q) becomes the contact's F_contact(q), and the force jumps by F_bond - F_contact at the
/// state q_b of the break. An evaluation at q_b decides the break and returns the right limit
/// f^+ = f(q_b) on the new branch. Central differences in velocity-Verlet form (CentralDifference-
/// Stepper) close a step with the half kick v_{n+1} = v_{n+1/2} - dt/2 M^-1 f(q_{n+1}) and open the
/// next with v_{n+3/2} = v_{n+1} - dt/2 M^-1 f(q_{n+1}). If both use f^+, the step that ends at
/// q_b is integrated as if the bond had been broken over its second half: the discrete work
/// 1/2 (f_n + f^+_{n+1}) . (q_{n+1} - q_n) misses 1/2 (F_bond - F_contact) . dq, an O(F dq) = O(dt)
/// error of the energy balance at every break (docs/theory/dem-bonds.md, section 6.4). The closing
/// half kick takes the left limit f^- (every cell that changed branch still on its committed
/// branch) and the opening one the right limit f^+: the break then happens *at* q_b, where the
/// released energy is the break energy the cell records, and each step integrates one smooth
/// force, so the balance T + U + D - W_ext keeps the scheme's O(dt^2).
///
/// A solver holds only a Thyra::ModelEvaluator; it asks for this interface with a dynamic_cast.
class BranchingResidual {
 public:
  virtual ~BranchingResidual() = default;
  /// Did the last evaluation move a cell of any rank to another branch than its committed one?
  /// The same answer on every rank, agreed in that evaluation's own reduction (no communication
  /// of this call's).
  virtual bool lastEvaluationBranched() const = 0;
  /// f^- - f^+ at the state of the last evaluation into \p jump (a member of the model's f
  /// space): the residual with every cell that changed branch in that evaluation responding on
  /// its committed branch, less the residual it returned. Zero outside the dofs of those cells.
  /// Collective; call it only when lastEvaluationBranched(), before the model is evaluated again.
  virtual void residualJump(Thyra::VectorBase<double>& jump) const = 0;
};

}  // namespace grainbridge
