#pragma once
/// \file ChainTopology.hpp
/// \brief Points on a line joined by two-point cells, distributed over MPI ranks.

#include "grainbridge/core/Types.hpp"

namespace grainbridge {

/// \brief The connectivity of a 1D chain: points 0..N-1, cell c joins points c and c+1.
///
/// A DE chain (points = particles, cells = bonds) and a 1D FE mesh (points = nodes,
/// cells = two-node elements) share it. Points are owned by contiguous blocks of ranks; each point
/// carries kDofsPerPoint dofs with global id kDofsPerPoint * point + component. A rank evaluates
/// every cell touching one of its points ("owner computes"), so the only communication is the
/// import of the neighbour points' state into the overlap map.
class ChainTopology {
 public:
  ChainTopology(long long numPoints, const RCP<const Comm>& comm);

  long long numPoints() const { return numPoints_; }
  long long numCells() const { return numPoints_ > 0 ? numPoints_ - 1 : 0; }

  /// Owned points are [firstOwnedPoint(), firstOwnedPoint() + numOwnedPoints()).
  long long firstOwnedPoint() const { return firstOwned_; }
  long long numOwnedPoints() const { return numOwned_; }
  bool ownsPoint(long long p) const { return p >= firstOwned_ && p < firstOwned_ + numOwned_; }

  /// Overlap points: owned points and their neighbours, [firstOverlapPoint(), +numOverlapPoints()).
  long long firstOverlapPoint() const { return firstOverlap_; }
  long long numOverlapPoints() const { return numOverlap_; }

  /// Cells touching an owned point: [firstCell(), firstCell() + numLocalCells()).
  long long firstCell() const { return firstCell_; }
  long long numLocalCells() const { return numLocalCells_; }
  /// True on exactly one rank per cell: the owner of its left point (for energies and sums).
  bool ownsCell(long long c) const { return ownsPoint(c); }

  /// Local index in the overlap dof map of (point, component).
  LO overlapDof(long long point, int component) const {
    return static_cast<LO>((point - firstOverlap_) * kDofsPerPoint + component);
  }
  /// Local index in the owned dof map of (owned point, component).
  LO ownedDof(long long point, int component) const {
    return static_cast<LO>((point - firstOwned_) * kDofsPerPoint + component);
  }

  const RCP<const Comm>& comm() const { return comm_; }
  const RCP<const Map>& ownedDofMap() const { return ownedDofMap_; }
  const RCP<const Map>& overlapDofMap() const { return overlapDofMap_; }
  /// Import from the owned to the overlap dof map.
  const RCP<const Import>& overlapImporter() const { return importer_; }
  /// The dofs of the overlap points this rank does not own (the neighbour ranks' points next to
  /// its block: at most two), and the import from the owned dof map to them: all a rank needs
  /// from the others when its owned values are written into the overlap vector in place.
  const RCP<const Map>& ghostDofMap() const { return ghostDofMap_; }
  const RCP<const Import>& ghostImporter() const { return ghostImporter_; }
  /// Local index in the overlap dof map of the first owned dof (the owned dofs follow in order).
  LO ownedOffsetInOverlap() const { return static_cast<LO>((firstOwned_ - firstOverlap_) * kDofsPerPoint); }
  /// A map holding every dof on rank 0 (for gathering output).
  const RCP<const Map>& rootDofMap() const { return rootDofMap_; }
  const RCP<const Import>& rootImporter() const { return rootImporter_; }

 private:
  long long numPoints_, firstOwned_, numOwned_, firstOverlap_, numOverlap_, firstCell_,
      numLocalCells_;
  RCP<const Comm> comm_;
  RCP<const Map> ownedDofMap_, overlapDofMap_, rootDofMap_, ghostDofMap_;
  RCP<const Import> importer_, rootImporter_, ghostImporter_;
};

}  // namespace grainbridge
