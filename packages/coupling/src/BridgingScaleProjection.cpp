#include "grainbridge/coupling/BridgingScaleProjection.hpp"

#include <cmath>
#include <map>
#include <sstream>

#include <Teuchos_LAPACK.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_Vector.hpp>

#include "grainbridge/core/Errors.hpp"
#include "grainbridge/coupling/GhostParticleInterpolation.hpp"

namespace grainbridge::coupling {

BridgingScaleProjection::BridgingScaleProjection(const std::vector<long long>& prescribedNodes,
                                                 const std::vector<long long>& particles,
                                                 const std::vector<double>& positions,
                                                 const std::vector<double>& masses,
                                                 const RCP<const Map>& particleDofMap,
                                                 const std::vector<double>& nodes,
                                                 const RCP<const Map>& nodeDofMap) {
  const int nA = static_cast<int>(prescribedNodes.size()), nS = static_cast<int>(particles.size());
  std::map<long long, int> column;  // prescribed node -> its index in A
  for (int i = 0; i < nA; ++i) {
    const long long a = prescribedNodes[i];
    if (a < 0 || a >= static_cast<long long>(nodes.size()))
      throw InputError("prescribed node " + std::to_string(a) + " is not a node of the mesh");
    column[a] = i;
  }
  // Interpolation matrix N (3 nS x 3 nA, row-major): the particle dofs as the element's
  // interpolation of the prescribed nodes' dofs (GhostParticleInterpolation::shapeMatrix, the same
  // field the ghosts follow).
  const int nr = kDofsPerPoint * nS, nc = kDofsPerPoint * nA;
  std::vector<double> N(static_cast<size_t>(nr) * nc, 0.0);
  for (int s = 0; s < nS; ++s) {
    long long e = 0;
    double S[18];
    const double x = positions.at(particles[s]);
    if (!GhostParticleInterpolation::shapeMatrix(nodes, x, e, S)) {
      std::ostringstream os;
      os << "projection particle " << particles[s] << " at x = " << x << " lies outside the mesh";
      throw InputError(os.str());
    }
    for (int k = 0; k < kDofsPerPoint; ++k)
      for (int j = 0; j < 2 * kDofsPerPoint; ++j) {
        const long long node = e + j / kDofsPerPoint;
        if (!column.count(node) || S[k * 6 + j] == 0.0) continue;
        N[static_cast<size_t>(kDofsPerPoint * s + k) * nc + kDofsPerPoint * column[node] + j % kDofsPerPoint] +=
            S[k * 6 + j];
      }
  }

  // Rows of P owned here.
  std::vector<GO> rows;
  for (long long a : prescribedNodes)
    if (nodeDofMap->isNodeGlobalElement(kDofsPerPoint * a))
      for (int k = 0; k < kDofsPerPoint; ++k) rows.push_back(kDofsPerPoint * a + k);
  const auto invalid = Teuchos::OrdinalTraits<Tpetra::global_size_t>::invalid();
  rowMap_ = rcp(new Map(invalid, Teuchos::ArrayView<const GO>(rows.data(), rows.size()), 0,
                        nodeDofMap->getComm()));
  auto P = rcp(new CrsMatrix(rowMap_, nr));

  // Normal equations (N^T M N) P = N^T M, every rank the same (replicated data); M holds the
  // kinetic-energy weights (m, m, m_omega) of the particle dofs.
  std::vector<double> A(static_cast<size_t>(nc) * nc, 0.0), B(static_cast<size_t>(nc) * nr, 0.0);
  for (int r = 0; r < nr; ++r) {
    const double m = masses.at(kDofsPerPoint * particles[r / kDofsPerPoint] + r % kDofsPerPoint);
    for (int i = 0; i < nc; ++i) {
      const double ni = N[static_cast<size_t>(r) * nc + i];
      if (ni == 0.0) continue;
      B[i + static_cast<size_t>(r) * nc] = ni * m;  // column-major nc x nr
      for (int j = 0; j < nc; ++j) A[i + static_cast<size_t>(j) * nc] += ni * m * N[static_cast<size_t>(r) * nc + j];
    }
  }
  // A is symmetric positive semi-definite; Cholesky fails exactly when the particles do not
  // determine every prescribed dof. Compare each pivot with the diagonal entry it started from.
  std::vector<double> L(A);
  Teuchos::LAPACK<int, double> lapack;
  int info = 0;
  lapack.POTRF('L', nc, L.data(), nc, &info);
  int weak = info > 0 ? info - 1 : -1;
  for (int i = 0; info == 0 && i < nc && weak < 0; ++i)
    if (!(L[i + i * nc] * L[i + i * nc] > 1e-12 * A[i + i * nc])) weak = i;
  if (weak >= 0) {
    std::ostringstream os;
    os << "the bridging-scale projection cannot determine prescribed node " << prescribedNodes[weak / kDofsPerPoint]
       << " (" << componentName(weak % kDofsPerPoint) << "): its elements hold too few projection particles "
       << "(each prescribed node needs particles in its elements, and two unknowns need two particle positions)";
    throw InputError(os.str());
  }
  lapack.POTRS('L', nc, nr, L.data(), nc, B.data(), nc, &info);
  for (int i = 0; i < nc; ++i) {
    const GO row = kDofsPerPoint * prescribedNodes[i / kDofsPerPoint] + i % kDofsPerPoint;
    if (!rowMap_->isNodeGlobalElement(row)) continue;
    std::vector<GO> cols;
    std::vector<double> vals;
    for (int r = 0; r < nr; ++r)
      if (B[i + static_cast<size_t>(r) * nc] != 0.0) {
        cols.push_back(kDofsPerPoint * particles[r / kDofsPerPoint] + r % kDofsPerPoint);
        vals.push_back(B[i + static_cast<size_t>(r) * nc]);
      }
    P->insertGlobalValues(row, static_cast<LO>(cols.size()), vals.data(), cols.data());
  }
  P->fillComplete(particleDofMap, rowMap_);
  P_ = P;
}

void BridgingScaleProjection::apply(const Vector& q, Vector& dhat) const { P_->apply(q, dhat); }

}  // namespace grainbridge::coupling
