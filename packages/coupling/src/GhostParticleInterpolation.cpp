#include "grainbridge/coupling/GhostParticleInterpolation.hpp"

#include <algorithm>
#include <sstream>

#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_Vector.hpp>

#include "grainbridge/core/Errors.hpp"

namespace grainbridge::coupling {

bool GhostParticleInterpolation::locate(const std::vector<double>& nodes, double x,
                                        long long& element, double& wLeft, double& wRight) {
  if (nodes.size() < 2 || !(x >= nodes.front() && x <= nodes.back())) return false;
  // First node strictly right of x, clamped so that x = nodes.back() falls in the last element.
  auto right = std::upper_bound(nodes.begin(), nodes.end(), x);
  if (right == nodes.end()) --right;
  if (right == nodes.begin()) ++right;
  element = (right - nodes.begin()) - 1;
  const double xa = nodes[element], xb = nodes[element + 1];
  wRight = (x - xa) / (xb - xa);
  wLeft = 1.0 - wRight;
  return true;
}

GhostParticleInterpolation::GhostParticleInterpolation(const std::vector<long long>& ghosts,
                                                       const std::vector<double>& particlePositions,
                                                       const RCP<const Map>& particleDofMap,
                                                       const std::vector<double>& nodes,
                                                       const RCP<const Map>& nodeDofMap) {
  // Rows: the dofs of the ghosts this rank owns in the DE chain.
  std::vector<GO> rows;
  for (long long g : ghosts) {
    if (g < 0 || g >= static_cast<long long>(particlePositions.size()))
      throw InputError("ghost particle " + std::to_string(g) + " is not a particle of the chain");
    if (particleDofMap->isNodeGlobalElement(kDofsPerPoint * g))
      for (int k = 0; k < kDofsPerPoint; ++k) rows.push_back(kDofsPerPoint * g + k);
  }
  const auto invalid = Teuchos::OrdinalTraits<Tpetra::global_size_t>::invalid();
  rowMap_ = rcp(new Map(invalid, Teuchos::ArrayView<const GO>(rows.data(), rows.size()), 0,
                        particleDofMap->getComm()));
  auto N = rcp(new CrsMatrix(rowMap_, 2));
  for (long long g : ghosts) {
    long long e = 0;
    double wl = 0.0, wr = 0.0;
    if (!locate(nodes, particlePositions[g], e, wl, wr)) {
      std::ostringstream os;
      os << "ghost particle " << g << " at x = " << particlePositions[g]
         << " lies outside every finite element (the mesh spans [" << (nodes.empty() ? 0 : nodes.front())
         << ", " << (nodes.empty() ? 0 : nodes.back()) << "])";
      throw InputError(os.str());
    }
    if (!particleDofMap->isNodeGlobalElement(kDofsPerPoint * g)) continue;
    for (int k = 0; k < kDofsPerPoint; ++k) {
      // Eqs. (25)-(27): the same hat functions for u, v and theta.
      const GO cols[2] = {kDofsPerPoint * e + k, kDofsPerPoint * (e + 1) + k};
      const double vals[2] = {wl, wr};
      N->insertGlobalValues(kDofsPerPoint * g + k, 2, vals, cols);
    }
  }
  N->fillComplete(nodeDofMap, rowMap_);
  N_ = N;
}

void GhostParticleInterpolation::apply(const Vector& d, Vector& qhat) const { N_->apply(d, qhat); }

}  // namespace grainbridge::coupling
