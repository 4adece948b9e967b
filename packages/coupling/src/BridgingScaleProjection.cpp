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
  // Shape-function matrix N (nS x nA): a particle sees the prescribed nodes of its element.
  std::vector<double> N(static_cast<size_t>(nS) * nA, 0.0);
  for (int s = 0; s < nS; ++s) {
    long long e = 0;
    double wl = 0.0, wr = 0.0;
    const double x = positions.at(particles[s]);
    if (!GhostParticleInterpolation::locate(nodes, x, e, wl, wr)) {
      std::ostringstream os;
      os << "projection particle " << particles[s] << " at x = " << x << " lies outside the mesh";
      throw InputError(os.str());
    }
    if (column.count(e)) N[s * nA + column[e]] += wl;
    if (column.count(e + 1)) N[s * nA + column[e + 1]] += wr;
  }

  // Rows of P owned here.
  std::vector<GO> rows;
  for (long long a : prescribedNodes)
    if (nodeDofMap->isNodeGlobalElement(kDofsPerPoint * a))
      for (int k = 0; k < kDofsPerPoint; ++k) rows.push_back(kDofsPerPoint * a + k);
  const auto invalid = Teuchos::OrdinalTraits<Tpetra::global_size_t>::invalid();
  rowMap_ = rcp(new Map(invalid, Teuchos::ArrayView<const GO>(rows.data(), rows.size()), 0,
                        nodeDofMap->getComm()));
  auto P = rcp(new CrsMatrix(rowMap_, nS));

  Teuchos::LAPACK<int, double> lapack;
  for (int k = 0; k < kDofsPerPoint; ++k) {
    // Normal equations (N^T M N) P_k = N^T M, every rank the same (replicated data).
    std::vector<double> A(static_cast<size_t>(nA) * nA, 0.0), B(static_cast<size_t>(nA) * nS, 0.0);
    for (int s = 0; s < nS; ++s) {
      const double m = masses.at(kDofsPerPoint * particles[s] + k);
      for (int i = 0; i < nA; ++i) {
        B[i + s * nA] = N[s * nA + i] * m;  // column-major nA x nS
        for (int j = 0; j < nA; ++j) A[i + j * nA] += N[s * nA + i] * m * N[s * nA + j];
      }
    }
    // A is symmetric positive semi-definite; Cholesky fails exactly when the particles do not
    // determine every prescribed node. Compare each pivot with the largest diagonal entry.
    double maxDiag = 0.0;
    for (int i = 0; i < nA; ++i) maxDiag = std::max(maxDiag, A[i + i * nA]);
    std::vector<double> L(A);
    int info = 0;
    lapack.POTRF('L', nA, L.data(), nA, &info);
    int weak = info > 0 ? info - 1 : -1;
    for (int i = 0; info == 0 && i < nA && weak < 0; ++i)
      if (!(L[i + i * nA] * L[i + i * nA] > 1e-12 * maxDiag)) weak = i;
    if (weak >= 0) {
      std::ostringstream os;
      os << "the bridging-scale projection cannot determine prescribed node " << prescribedNodes[weak]
         << ": its elements hold too few projection particles (each prescribed node needs particles in"
         << " its elements, and two unknowns need two particle positions)";
      throw InputError(os.str());
    }
    lapack.POTRS('L', nA, nS, L.data(), nA, B.data(), nA, &info);
    for (int i = 0; i < nA; ++i) {
      const GO row = kDofsPerPoint * prescribedNodes[i] + k;
      if (!rowMap_->isNodeGlobalElement(row)) continue;
      std::vector<GO> cols;
      std::vector<double> vals;
      for (int s = 0; s < nS; ++s)
        if (B[i + s * nA] != 0.0) {
          cols.push_back(kDofsPerPoint * particles[s] + k);
          vals.push_back(B[i + s * nA]);
        }
      P->insertGlobalValues(row, static_cast<LO>(cols.size()), vals.data(), cols.data());
    }
  }
  P->fillComplete(particleDofMap, rowMap_);
  P_ = P;
}

void BridgingScaleProjection::apply(const Vector& q, Vector& dhat) const { P_->apply(q, dhat); }

}  // namespace grainbridge::coupling
