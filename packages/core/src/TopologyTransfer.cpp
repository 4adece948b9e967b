#include "grainbridge/core/TopologyTransfer.hpp"

#include <algorithm>
#include <cmath>

#include <Teuchos_CommHelpers.hpp>
#include <Thyra_TpetraThyraWrappers.hpp>
#include <Tpetra_Import.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_MultiVector.hpp>
#include <Tpetra_Vector.hpp>

#include "grainbridge/core/Errors.hpp"

namespace grainbridge {
namespace {

RCP<const Map> mapOf(const std::vector<GO>& gids, const RCP<const Comm>& comm) {
  const auto invalid = Teuchos::OrdinalTraits<Tpetra::global_size_t>::invalid();
  return rcp(new Map(invalid, Teuchos::ArrayView<const GO>(gids.data(), gids.size()), 0, comm));
}

}  // namespace

TopologyTransfer::TopologyTransfer(const MechanicsModelEvaluator& from, const MechanicsModelEvaluator& to,
                                   TopologyChange change)
    : from_(from), to_(to), change_(std::move(change)) {
  change_.checkSizes(from.numPoints(), to.numPoints(), from.moduleName() + " (old) and " + to.moduleName() + " (new)");
  const int d = from.dofsPerPoint();
  if (to.dofsPerPoint() != d)
    throw InputError("topology change: " + from.moduleName() + " has " + std::to_string(d) + " dofs per point, " +
                     to.moduleName() + " " + std::to_string(to.dofsPerPoint()));
  if (from.hasHistory() && to.hasHistory() && from.cellState()->names() != to.cellState()->names())
    throw InputError("topology change: the history variables of " + to.moduleName() +
                     " are not those of " + from.moduleName() + " (the cell laws differ)");
  const RCP<const Comm>& comm = to.topology().comm();

  // Points: the old all-dof ids of the kept points this rank owns in the new layout.
  const ChainTopology& topo = to.topology();
  keptLid_.assign(static_cast<size_t>(topo.numOwnedPoints() * d), -1);
  std::vector<GO> gids;
  for (long long p = topo.firstOwnedPoint(); p < topo.firstOwnedPoint() + topo.numOwnedPoints(); ++p) {
    const long long old = change_.oldPoint(p);
    if (old < 0) continue;
    for (int k = 0; k < d; ++k) {
      keptLid_[static_cast<size_t>(topo.ownedDof(p, k))] = static_cast<LO>(gids.size());
      gids.push_back(static_cast<GO>(d) * old + k);
    }
  }
  keptDofMap_ = mapOf(gids, comm);
  pointImport_ = rcp(new Import(from.dofSplit().allMap(), keptDofMap_));

  // Cells: the old owned cells (one rank each), and the old ids of the kept cells evaluated here.
  if (from.hasHistory() && to.hasHistory()) {
    const ChainTopology& old = from.topology();
    std::vector<GO> owned, kept;
    for (long long c = old.firstOwnedPoint(); c < old.firstOwnedPoint() + old.numOwnedPoints(); ++c)
      if (c < old.numCells()) owned.push_back(c);
    const CellState& s = *to.cellState();
    for (long long c = s.firstCell(); c < s.firstCell() + s.numCells(); ++c)
      if (change_.oldCell(c) >= 0) kept.push_back(change_.oldCell(c));
    oldCellMap_ = mapOf(owned, comm);
    keptCellMap_ = mapOf(kept, comm);
    cellImport_ = rcp(new Import(oldCellMap_, keptCellMap_));
  }
}

Teuchos::RCP<Thyra::VectorBase<double>> TopologyTransfer::transfer(const Thyra::VectorBase<double>& fromFree,
                                                                   double t, double lambda, int derivative,
                                                                   double* jump) const {
  const int d = from_.dofsPerPoint();
  Vector oldAll(from_.dofSplit().allMap());
  from_.allDofValues(&fromFree, t, lambda, derivative, oldAll);
  Vector kept(keptDofMap_);
  kept.doImport(oldAll, *pointImport_, Tpetra::INSERT);

  const ChainTopology& topo = to_.topology();
  Vector all(to_.dofSplit().allMap());
  {
    auto a = all.getLocalViewHost(Tpetra::Access::OverwriteAll);
    auto k = kept.getLocalViewHost(Tpetra::Access::ReadOnly);
    std::vector<double> values(static_cast<size_t>(d));
    for (long long p = topo.firstOwnedPoint(); p < topo.firstOwnedPoint() + topo.numOwnedPoints(); ++p) {
      const LO first = topo.ownedDof(p, 0);
      if (keptLid_[static_cast<size_t>(first)] >= 0) {
        for (int c = 0; c < d; ++c) a(first + c, 0) = k(keptLid_[static_cast<size_t>(first + c)], 0);
        continue;
      }
      std::fill(values.begin(), values.end(), 0.0);
      if (newValues_) newValues_(p, derivative, values.data());
      for (int c = 0; c < d; ++c) a(first + c, 0) = values[static_cast<size_t>(c)];
    }
  }
  auto free = rcp(new Vector(to_.dofSplit().freeMap()));
  to_.dofSplit().gatherFree(all, *free);
  if (jump) {
    Vector prescribed(to_.dofSplit().allMap());
    to_.allDofValues(nullptr, t, lambda, derivative, prescribed);
    auto a = all.getLocalViewHost(Tpetra::Access::ReadOnly);
    auto b = prescribed.getLocalViewHost(Tpetra::Access::ReadOnly);
    double local = 0.0;
    for (LO i : to_.dofSplit().prescribedToAll()) local = std::max(local, std::abs(b(i, 0) - a(i, 0)));
    Teuchos::reduceAll<int, double>(*topo.comm(), Teuchos::REDUCE_MAX, local, Teuchos::outArg(*jump));
  }
  return Thyra::createVector<double, LO, GO, Node>(free, to_.get_x_space());
}

TopologyTransfer::History TopologyTransfer::history() const {
  History h;
  if (!to_.hasHistory()) return h;
  const CellState& to = *to_.cellState();
  const int s = to.size();
  const size_t n = static_cast<size_t>(to.numCells()) * static_cast<size_t>(s);
  h.committed.assign(n, 0.0);
  h.trial.assign(n, 0.0);
  // New cells (and every cell when the old model has no history): the new law's initial history.
  const CellKernel& kernel = *to_.kernelPointer();
  for (long long c = to.firstCell(); c < to.firstCell() + to.numCells(); ++c) {
    const size_t at = static_cast<size_t>(c - to.firstCell()) * static_cast<size_t>(s);
    if (cellImport_ && change_.oldCell(c) >= 0) continue;
    kernel.initialHistory(c, &h.committed[at]);
    std::copy(h.committed.begin() + at, h.committed.begin() + at + s, h.trial.begin() + at);
  }
  if (!cellImport_) return h;

  // Kept cells: committed (columns 0..s-1) and trial (s..2s-1) of their old owner, by old cell id.
  const CellState& from = *from_.cellState();
  MultiVector oldHistory(oldCellMap_, static_cast<size_t>(2 * s));
  {
    auto v = oldHistory.getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (LO i = 0; i < static_cast<LO>(oldCellMap_->getNodeNumElements()); ++i) {
      const long long c = oldCellMap_->getGlobalElement(i);
      for (int j = 0; j < s; ++j) {
        v(i, j) = from.committed(c)[j];
        v(i, s + j) = from.trial(c)[j];
      }
    }
  }
  MultiVector keptHistory(keptCellMap_, static_cast<size_t>(2 * s));
  keptHistory.doImport(oldHistory, *cellImport_, Tpetra::INSERT);
  auto v = keptHistory.getLocalViewHost(Tpetra::Access::ReadOnly);
  LO i = 0;
  for (long long c = to.firstCell(); c < to.firstCell() + to.numCells(); ++c) {
    if (change_.oldCell(c) < 0) continue;
    const size_t at = static_cast<size_t>(c - to.firstCell()) * static_cast<size_t>(s);
    for (int j = 0; j < s; ++j) {
      h.committed[at + static_cast<size_t>(j)] = v(i, j);
      h.trial[at + static_cast<size_t>(j)] = v(i, s + j);
    }
    ++i;
  }
  return h;
}

}  // namespace grainbridge
