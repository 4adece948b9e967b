#pragma once
/// \file DofSplit.hpp
/// \brief The split of a module's dofs into free and prescribed ones (the seed's Q / Q-hat for
/// particles and D / D-hat for FE nodes).

#include <cstdint>
#include <vector>

#include "grainbridge/core/Types.hpp"

namespace grainbridge {

/// \brief Free / prescribed partition of a distributed dof map.
///
/// The full ("all") dof map is split into two compact, contiguous maps: the free dofs, which are the
/// unknowns a solver sees, and the prescribed dofs, whose values come from boundary data (or, in
/// the coupling module, from the other model: ghost particles Q-hat = N_QD D + N_QD-hat D-hat,
/// seed eq. 27). The split respects ownership, so gathering and scattering are local.
/// Global ids of free dofs follow the order of the all-dof ids.
class DofSplit {
 public:
  /// \param allMap owned all-dof map; \param overlapMap and \param importer the overlap map of
  /// the module and the import owned -> overlap; \param prescribed one flag per owned dof.
  DofSplit(const RCP<const Map>& allMap, const RCP<const Map>& overlapMap,
           const RCP<const Import>& importer, const std::vector<bool>& prescribed);

  const RCP<const Map>& allMap() const { return allMap_; }
  const RCP<const Map>& freeMap() const { return freeMap_; }
  const RCP<const Map>& prescribedMap() const { return prescribedMap_; }

  Tpetra::global_size_t numGlobalFree() const { return freeMap_->getGlobalNumElements(); }
  Tpetra::global_size_t numGlobalPrescribed() const {
    return prescribedMap_->getGlobalNumElements();
  }

  /// Is owned dof (local id in allMap) prescribed?
  bool isPrescribed(LO allLid) const { return prescribed_[static_cast<size_t>(allLid)]; }
  /// Local id in freeMap (or prescribedMap) of owned all-dof \p allLid.
  LO splitLid(LO allLid) const { return splitLid_[static_cast<size_t>(allLid)]; }
  /// Free global id of the overlap dof \p overlapLid, or -1 when it is prescribed.
  GO freeGidOfOverlapDof(LO overlapLid) const {
    return overlapFreeGid_[static_cast<size_t>(overlapLid)];
  }

  /// Owned all-dof local id of each free dof (in free local order), and of each prescribed dof.
  const std::vector<LO>& freeToAll() const { return freeToAll_; }
  /// Copies the free entries of the free-ordered local array \p from into the all-ordered \p to
  /// (\p toAll), or of the all-ordered \p from into the free-ordered \p to, and returns
  /// FirstNonFinite's flags of the values copied. The free dofs are copied run by run of
  /// consecutive all-dof ids: a chain held at a few dofs has a few runs, so the explicit step's
  /// gathers and scatters are contiguous copies (issue 16).
  std::uint64_t copyFreeFlagging(const double* from, double* to, bool toAll) const;
  const std::vector<LO>& prescribedToAll() const { return prescribedToAll_; }

  /// all = [free; prescribed] in all-dof numbering (local, no communication).
  void scatter(const Vector& free, const Vector& prescribed, Vector& all) const;
  /// free = all restricted to free dofs.
  void gatherFree(const Vector& all, Vector& free) const;
  /// gatherFree, and the local free index of the first non-finite entry of free (or
  /// FirstNonFinite::kNone), found in the same pass.
  LO gatherFreeFindingNonFinite(const Vector& all, Vector& free) const;
  /// prescribed = all restricted to prescribed dofs.
  void gatherPrescribed(const Vector& all, Vector& prescribed) const;

 private:
  RCP<const Map> allMap_, freeMap_, prescribedMap_;
  std::vector<bool> prescribed_;
  std::vector<LO> splitLid_, freeToAll_, prescribedToAll_;
  /// A run of free dofs with consecutive all-dof ids: free local ids [free, free + length) are
  /// all-dof local ids [all, all + length); freeToAll_ as runs, in free order.
  struct Run {
    LO free, all, length;
  };
  std::vector<Run> freeRuns_;
  std::vector<GO> overlapFreeGid_;
};

}  // namespace grainbridge
