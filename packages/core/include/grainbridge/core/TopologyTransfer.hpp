#pragma once
/// \file TopologyTransfer.hpp
/// \brief Moves a state (x, x', x'' of the free dofs, and the cells' history) from a model of one
/// chain layout onto a model of another, with points added or removed and another partition
/// over the ranks: Tpetra Imports by global point id and by global cell id.

#include <functional>
#include <vector>

#include <Teuchos_RCP.hpp>
#include <Thyra_VectorBase.hpp>

#include "grainbridge/core/MechanicsModelEvaluator.hpp"
#include "grainbridge/core/TopologyChange.hpp"

namespace grainbridge {

/// \brief The transfer of a state from \p from (the old layout) onto \p to (the new layout),
/// point and cell ids related by a TopologyChange.
///
/// *Fields.* With d = dofsPerPoint() (data of the models, equal for both), the all-dof id of
/// component k of point p is d p + k in both layouts. The new rank that owns new point p'
/// = newPoint(p) needs the old all-dofs d p + k from whichever rank owned p: one Tpetra Import
/// from the old owned all-dof map onto the map of the old ids of the new owned kept points.
/// Then, on the owned all-dofs of the new layout,
///
///   u_new(p', k) = u_old(oldPoint(p'), k)        for a kept point (free or prescribed in the
///                                                  old layout: MechanicsModelEvaluator::allDofValues),
///   u_new(p', k) = v(p', derivative)[k]           for a new point (setNewPointValues(); default 0:
///                                                  at rest at its reference position),
///
/// and the new state is u_new restricted to the new free dofs (DofSplit::gatherFree). A dof that
/// is prescribed in the new layout takes its value from its condition; transfer(..., &jump)
/// reports max |prescribed - u_new| over the ranks, as StateTransfer does.
///
/// *History.* The committed and the trial history of the old owned cells (one per cell, the
/// owner of its left point) are the 2 s columns of a MultiVector on the old owned-cell map
/// (gids = old cell ids, s = CellKernel::historySize()); one Import brings them onto the map of
/// the old ids of the kept cells the new rank evaluates (owned cells and the straddling one, so a
/// gid may sit on two ranks). New cells start from the new kernel's initialHistory(); removed
/// cells are dropped.
///
/// Both models must live on the same communicator. The Imports are built once, in the
/// constructor; each transfer is one doImport and local copies.
class TopologyTransfer {
 public:
  /// Values of new point \p newPoint for \p derivative (0, 1, 2: x, x', x''): d values.
  using NewPointValues = std::function<void(long long newPoint, int derivative, double* values)>;

  /// InputError if \p change does not map from.numPoints() onto to.numPoints() points, if the
  /// models have different dofs per point, or if both have history with different variables.
  TopologyTransfer(const MechanicsModelEvaluator& from, const MechanicsModelEvaluator& to,
                   TopologyChange change);

  /// The initial values of new points (default: zero displacement, velocity and acceleration).
  void setNewPointValues(NewPointValues values) { newValues_ = std::move(values); }

  /// The field \p fromFree (derivative 0, 1, 2) of the old model's free dofs at time \p t and
  /// load factor \p lambda, as a new vector of the new model's x space. If \p jump is given it
  /// receives, on every rank, max |new prescribed value - transferred value| over the dofs that
  /// are prescribed in the new layout.
  Teuchos::RCP<Thyra::VectorBase<double>> transfer(const Thyra::VectorBase<double>& fromFree, double t,
                                                   double lambda, int derivative,
                                                   double* jump = nullptr) const;

  /// The history of the cells the new model evaluates on this rank, cell-major as CellState
  /// holds it (to.cellState()->numCells() * s values each); empty if the new model has none.
  struct History {
    std::vector<double> committed, trial;
  };
  History history() const;

  const TopologyChange& change() const { return change_; }

 private:
  const MechanicsModelEvaluator& from_;
  const MechanicsModelEvaluator& to_;
  TopologyChange change_;
  NewPointValues newValues_;
  /// Old all-dof ids of the kept points the new layout owns here, and the Import onto them.
  RCP<const Map> keptDofMap_;
  RCP<const Import> pointImport_;
  /// Per owned new all-dof (local id): its local id in keptDofMap_, or -1 for a new point.
  std::vector<LO> keptLid_;
  /// The old owned cells, the old ids of the kept cells the new model evaluates here, the Import.
  RCP<const Map> oldCellMap_, keptCellMap_;
  RCP<const Import> cellImport_;
};

}  // namespace grainbridge
