#pragma once
/// \file TopologyChange.hpp
/// \brief Which points (and so which cells) of a chain remain, are removed or are new when its
/// layout changes during a run: the old -> new global id map.

#include <string>
#include <vector>

#include "grainbridge/core/BoundaryConditions.hpp"

namespace grainbridge {

/// \brief The map of global point ids of an old layout (points 0..oldNumPoints()-1) onto a new
/// one (0..newNumPoints()-1): newPoint(p) is the new id of old point p, or -1 if p is removed; a
/// new id that no old point maps to is a new point.
///
/// Cells follow the points. A cell of a chain joins points c and c + 1, so new cell c' is the
/// old cell c = oldPoint(c') when both of its points remain and stay neighbours,
/// oldPoint(c' + 1) = c + 1; any other new cell is new (it starts with its law's initial
/// history), and an old cell whose points do not stay neighbours is removed (its history is
/// dropped). Growing a chain by k points at its end keeps every id (appended()); cutting it
/// back by k does too (removedFromEnd()); any other change (points removed at the start, a
/// renumbering) is an explicit map.
///
/// The map is data only: it knows nothing of the ranks. TopologyTransfer moves a state by it,
/// MechanicsModelEvaluator::withTopology builds the model of the new layout.
/// docs/architecture-state.md, "Changing the layout during a run".
class TopologyChange {
 public:
  /// \param oldToNew one entry per old point: its new id in [0, \p newNumPoints), or -1
  /// (removed). InputError (naming the entry) if an id is out of range or two old points map
  /// onto one new id, or if \p newNumPoints < 1.
  TopologyChange(long long newNumPoints, std::vector<long long> oldToNew);

  /// The chain of \p oldNumPoints grown by \p k >= 0 points after its last one (ids kept).
  static TopologyChange appended(long long oldNumPoints, long long k);
  /// The chain of \p oldNumPoints cut back by its last \p k points, 0 <= k < oldNumPoints.
  static TopologyChange removedFromEnd(long long oldNumPoints, long long k);

  long long oldNumPoints() const { return static_cast<long long>(oldToNew_.size()); }
  long long newNumPoints() const { return static_cast<long long>(newToOld_.size()); }
  long long oldNumCells() const { return oldNumPoints() > 0 ? oldNumPoints() - 1 : 0; }
  long long newNumCells() const { return newNumPoints() - 1; }

  /// New id of old point \p p (in [0, oldNumPoints())), -1 if it is removed.
  long long newPoint(long long p) const { return oldToNew_[static_cast<size_t>(p)]; }
  /// Old id of new point \p p (in [0, newNumPoints())), -1 if it is new.
  long long oldPoint(long long p) const { return newToOld_[static_cast<size_t>(p)]; }
  /// Old id of new cell \p c (joining new points c and c + 1), -1 if it is a new cell.
  long long oldCell(long long c) const;
  /// New id of old cell \p c, -1 if it is removed.
  long long newCell(long long c) const;

  long long numRemovedPoints() const { return oldNumPoints() - numKept_; }
  long long numNewPoints() const { return newNumPoints() - numKept_; }

  /// \p conditions (of the old layout) on the new ids: every condition moves with its point.
  /// InputError naming the condition if it acts on a removed point (the caller must drop or
  /// move it first).
  BoundaryConditionSet mapConditions(const BoundaryConditionSet& conditions) const;

  /// Throws InputError unless the map is one of \p oldNumPoints old points onto \p newNumPoints
  /// new ones; \p what names the models for the message.
  void checkSizes(long long oldNumPoints, long long newNumPoints, const std::string& what) const;

 private:
  std::vector<long long> oldToNew_, newToOld_;
  long long numKept_ = 0;
};

}  // namespace grainbridge
