#include "grainbridge/core/ChainTopology.hpp"

#include <algorithm>
#include <numeric>
#include <vector>

#include <Tpetra_Import.hpp>
#include <Tpetra_Map.hpp>

#include "grainbridge/core/Errors.hpp"

namespace grainbridge {
namespace {

RCP<const Map> dofMapOfPoints(long long first, long long count, const RCP<const Comm>& comm) {
  std::vector<GO> gids(static_cast<size_t>(count * kDofsPerPoint));
  std::iota(gids.begin(), gids.end(), static_cast<GO>(first * kDofsPerPoint));
  const auto invalid = Teuchos::OrdinalTraits<Tpetra::global_size_t>::invalid();
  return rcp(new Map(invalid, Teuchos::ArrayView<const GO>(gids.data(), gids.size()), 0, comm));
}

}  // namespace

ChainTopology::ChainTopology(long long numPoints, const RCP<const Comm>& comm)
    : numPoints_(numPoints), comm_(comm) {
  if (numPoints < 1) throw InputError("a chain needs at least one point");
  // Contiguous blocks, the first (N mod P) ranks get one point more.
  const long long P = comm->getSize(), r = comm->getRank();
  const long long base = numPoints / P, extra = numPoints % P;
  numOwned_ = base + (r < extra ? 1 : 0);
  firstOwned_ = r * base + std::min(r, extra);
  if (numOwned_ > 0) {
    firstOverlap_ = std::max(0LL, firstOwned_ - 1);
    const long long lastOverlap = std::min(numPoints - 1, firstOwned_ + numOwned_);
    numOverlap_ = lastOverlap - firstOverlap_ + 1;
    firstCell_ = std::max(0LL, firstOwned_ - 1);
    const long long lastCell = std::min(numCells() - 1, firstOwned_ + numOwned_ - 1);
    numLocalCells_ = std::max(0LL, lastCell - firstCell_ + 1);
  } else {
    firstOverlap_ = firstOwned_;
    numOverlap_ = 0;
    firstCell_ = 0;
    numLocalCells_ = 0;
  }
  ownedDofMap_ = dofMapOfPoints(firstOwned_, numOwned_, comm);
  overlapDofMap_ = dofMapOfPoints(firstOverlap_, numOverlap_, comm);
  importer_ = rcp(new Import(ownedDofMap_, overlapDofMap_));
  {
    std::vector<GO> ghosts;
    for (long long p = firstOverlap_; p < firstOverlap_ + numOverlap_; ++p)
      if (!ownsPoint(p))
        for (int k = 0; k < kDofsPerPoint; ++k) ghosts.push_back(static_cast<GO>(p * kDofsPerPoint + k));
    const auto invalid = Teuchos::OrdinalTraits<Tpetra::global_size_t>::invalid();
    ghostDofMap_ = rcp(new Map(invalid, Teuchos::ArrayView<const GO>(ghosts.data(), ghosts.size()), 0, comm));
    ghostImporter_ = rcp(new Import(ownedDofMap_, ghostDofMap_));
  }
  rootDofMap_ = dofMapOfPoints(0, comm->getRank() == 0 ? numPoints : 0, comm);
  rootImporter_ = rcp(new Import(ownedDofMap_, rootDofMap_));
}

}  // namespace grainbridge
