#include "grainbridge/coupling/GhostParticleInterpolation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_Vector.hpp>

#include "grainbridge/core/Errors.hpp"

namespace grainbridge::coupling {

bool GhostParticleInterpolation::locate(const std::vector<double>& nodes, double x,
                                        long long& element, double& wLeft, double& wRight) {
  if (nodes.size() < 2) return false;
  // A particle meant to sit on an end node may land a round-off outside the mesh (its centre is a
  // sum of spacings: the mirrored layout's chain, Continuum Side = Left, ends on the mesh's last
  // node from the other side): within 1e-12 of the end element it is on the node. That sum's
  // round-off grows with |x| (an ulp of 10 m is 1.8e-15 m, 1e-12 of a 2 mm element 2e-15 m): a few
  // ulps of the node's coordinate are allowed too.
  const size_t n = nodes.size();
  const auto ulps = [](double at) { return 16.0 * std::numeric_limits<double>::epsilon() * std::abs(at); };
  const double below = 1e-12 * (nodes[1] - nodes[0]) + ulps(nodes[0]);
  const double above = 1e-12 * (nodes[n - 1] - nodes[n - 2]) + ulps(nodes[n - 1]);
  if (!(x >= nodes.front() - below && x <= nodes.back() + above)) return false;
  // First node strictly right of x, clamped so that x = nodes.back() falls in the last element.
  auto right = std::upper_bound(nodes.begin(), nodes.end(), x);
  if (right == nodes.end()) --right;
  if (right == nodes.begin()) ++right;
  element = (right - nodes.begin()) - 1;
  const double xa = nodes[element], xb = nodes[element + 1];
  wRight = (x - xa) / (xb - xa);
  // A particle meant to sit on a node lands ~1e-18 m off it (its centre is a sum of spacings):
  // snap, so that it does not see the neighbouring element with a weight of round-off size.
  const double snap = 1e-12 + ulps(x) / (xb - xa);
  if (wRight < snap) wRight = 0.0;
  if (wRight > 1.0 - snap) wRight = 1.0;
  wLeft = 1.0 - wRight;
  return true;
}

bool GhostParticleInterpolation::shapeMatrix(const std::vector<double>& nodes, double x,
                                             long long& element, double* S) {
  double wl = 0.0, wr = 0.0;
  if (!locate(nodes, x, element, wl, wr)) return false;
  const double bubble = 0.5 * (nodes[element + 1] - nodes[element]) * wl * wr;  // (h/2) xi (1 - xi)
  for (int i = 0; i < 18; ++i) S[i] = 0.0;
  S[0 * 6 + 0] = wl;  // u
  S[0 * 6 + 3] = wr;
  S[1 * 6 + 1] = wl;  // v, with the shear-free quadratic term in the nodal rotations
  S[1 * 6 + 4] = wr;
  S[1 * 6 + 2] = bubble;
  S[1 * 6 + 5] = -bubble;
  S[2 * 6 + 2] = wl;  // theta
  S[2 * 6 + 5] = wr;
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
  auto N = rcp(new CrsMatrix(rowMap_, 2 * kDofsPerPoint));
  for (long long g : ghosts) {
    long long e = 0;
    double S[18];
    if (!shapeMatrix(nodes, particlePositions[g], e, S)) {
      std::ostringstream os;
      os << "ghost particle " << g << " at x = " << particlePositions[g]
         << " lies outside every finite element (the mesh spans [" << (nodes.empty() ? 0 : nodes.front())
         << ", " << (nodes.empty() ? 0 : nodes.back()) << "])";
      throw InputError(os.str());
    }
    if (!particleDofMap->isNodeGlobalElement(kDofsPerPoint * g)) continue;
    for (int k = 0; k < kDofsPerPoint; ++k) {
      // Eqs. (25)-(27): row k of the element's interpolation.
      GO cols[6];
      double vals[6];
      LO n = 0;
      for (int j = 0; j < 6; ++j)
        if (S[k * 6 + j] != 0.0) {
          cols[n] = kDofsPerPoint * (e + j / kDofsPerPoint) + j % kDofsPerPoint;
          vals[n++] = S[k * 6 + j];
        }
      N->insertGlobalValues(kDofsPerPoint * g + k, n, vals, cols);
    }
  }
  N->fillComplete(nodeDofMap, rowMap_);
  N_ = N;
}

void GhostParticleInterpolation::apply(const Vector& d, Vector& qhat) const { N_->apply(d, qhat); }

}  // namespace grainbridge::coupling
