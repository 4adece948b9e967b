#include "grainbridge/core/DofSplit.hpp"

#include <Tpetra_Import.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_Vector.hpp>

#include "grainbridge/core/Errors.hpp"
#include "grainbridge/core/FirstNonFinite.hpp"

namespace grainbridge {

DofSplit::DofSplit(const RCP<const Map>& allMap, const RCP<const Map>& overlapMap,
                   const RCP<const Import>& importer, const std::vector<bool>& prescribed)
    : allMap_(allMap), prescribed_(prescribed) {
  const size_t n = allMap->getNodeNumElements();
  if (prescribed.size() != n) throw std::logic_error("DofSplit: one flag per owned dof expected");
  size_t nPresc = 0;
  for (bool b : prescribed) nPresc += b ? 1 : 0;
  const size_t nFree = n - nPresc;
  const auto comm = allMap->getComm();
  const auto invalid = Teuchos::OrdinalTraits<Tpetra::global_size_t>::invalid();
  freeMap_ = rcp(new Map(invalid, nFree, 0, comm));
  prescribedMap_ = rcp(new Map(invalid, nPresc, 0, comm));

  splitLid_.resize(n);
  LO iFree = 0, iPresc = 0;
  for (size_t i = 0; i < n; ++i) {
    splitLid_[i] = prescribed[i] ? iPresc++ : iFree++;
    (prescribed[i] ? prescribedToAll_ : freeToAll_).push_back(static_cast<LO>(i));
  }
  for (size_t j = 0; j < freeToAll_.size(); ++j) {
    const LO f = static_cast<LO>(j), a = freeToAll_[j];
    if (!freeRuns_.empty() && freeRuns_.back().all + freeRuns_.back().length == a)
      ++freeRuns_.back().length;
    else
      freeRuns_.push_back({f, a, 1});
  }

  // Free global id of every overlap dof: owners fill an owned vector, the importer spreads it.
  // Global ids are below 2^53, so a double holds them exactly.
  Vector owned(allMap), overlap(overlapMap);
  {
    auto v = owned.getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (size_t i = 0; i < n; ++i)
      v(i, 0) = prescribed[i] ? -1.0 : static_cast<double>(freeMap_->getGlobalElement(splitLid_[i]));
  }
  overlap.doImport(owned, *importer, Tpetra::INSERT);
  auto ov = overlap.getLocalViewHost(Tpetra::Access::ReadOnly);
  overlapFreeGid_.resize(overlapMap->getNodeNumElements());
  for (size_t i = 0; i < overlapFreeGid_.size(); ++i)
    overlapFreeGid_[i] = static_cast<GO>(ov(i, 0));
}

void DofSplit::scatter(const Vector& free, const Vector& prescribed, Vector& all) const {
  auto f = free.getLocalViewHost(Tpetra::Access::ReadOnly);
  auto p = prescribed.getLocalViewHost(Tpetra::Access::ReadOnly);
  auto a = all.getLocalViewHost(Tpetra::Access::OverwriteAll);
  for (size_t j = 0; j < freeToAll_.size(); ++j) a(freeToAll_[j], 0) = f(j, 0);
  for (size_t j = 0; j < prescribedToAll_.size(); ++j) a(prescribedToAll_[j], 0) = p(j, 0);
}

void DofSplit::gatherFree(const Vector& all, Vector& free) const {
  auto a = all.getLocalViewHost(Tpetra::Access::ReadOnly);
  auto f = free.getLocalViewHost(Tpetra::Access::OverwriteAll);
  for (size_t j = 0; j < freeToAll_.size(); ++j) f(j, 0) = a(freeToAll_[j], 0);
}

LO DofSplit::gatherFreeFindingNonFinite(const Vector& all, Vector& free) const {
  auto a = all.getLocalViewHost(Tpetra::Access::ReadOnly);
  auto f = free.getLocalViewHost(Tpetra::Access::OverwriteAll);
  const double* ap = a.data();
  double* fp = f.data();
  const std::uint64_t bad = copyFreeFlagging(ap, fp, false);
  return bad ? FirstNonFinite::firstIn(fp, freeToAll_.size()) : FirstNonFinite::kNone;
}

std::uint64_t DofSplit::copyFreeFlagging(const double* from, double* to, bool toAll) const {
  std::uint64_t flags = 0;
  for (const Run& r : freeRuns_) {  // contiguous copies
    const double* src = from + (toAll ? r.free : r.all);
    double* dst = to + (toAll ? r.all : r.free);
    flags |= FirstNonFinite::copyFlagging(
        static_cast<std::size_t>(r.length), [src](std::size_t j) { return src[j]; },
        [dst](std::size_t j, double v) { dst[j] = v; });
  }
  return flags;
}

void DofSplit::gatherPrescribed(const Vector& all, Vector& prescribed) const {
  auto a = all.getLocalViewHost(Tpetra::Access::ReadOnly);
  auto p = prescribed.getLocalViewHost(Tpetra::Access::OverwriteAll);
  for (size_t j = 0; j < prescribedToAll_.size(); ++j) p(j, 0) = a(prescribedToAll_[j], 0);
}

}  // namespace grainbridge
