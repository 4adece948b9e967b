#include "grainbridge/coupling/BridgingScaleProjection.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <utility>
#include <sstream>

#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_Vector.hpp>

#include "grainbridge/core/Errors.hpp"
#include "grainbridge/coupling/GhostParticleInterpolation.hpp"

// LAPACK's banded Cholesky (Teuchos::LAPACK wraps the general band LU, not this one).
extern "C" {
void dpbtrf_(const char* uplo, const int* n, const int* kd, double* ab, const int* ldab, int* info);
void dpbtrs_(const char* uplo, const int* n, const int* kd, const int* nrhs, const double* ab, const int* ldab,
             double* b, const int* ldb, int* info);
}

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
  // Interpolation matrix N (3 nS x 3 nA), sparse by rows: the particle dofs as the element's
  // interpolation of the prescribed nodes' dofs (GhostParticleInterpolation::shapeMatrix, the same
  // field the ghosts follow). A particle row has at most 6 entries (the dofs of its element's two
  // nodes).
  const int nr = kDofsPerPoint * nS, nc = kDofsPerPoint * nA;
  std::vector<std::vector<std::pair<int, double>>> N(nr);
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
        const auto it = column.find(e + j / kDofsPerPoint);
        if (it == column.end() || S[k * 6 + j] == 0.0) continue;
        N[kDofsPerPoint * s + k].emplace_back(kDofsPerPoint * it->second + j % kDofsPerPoint, S[k * 6 + j]);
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

  // Normal matrix A = N^T M N (M: the kinetic-energy weights (m, m, m_omega) of the particle
  // dofs), every rank the same (replicated data). A couples only dofs of nodes that share an
  // element, so it is banded: kd = its half bandwidth in the order of prescribedNodes.
  std::vector<double> weight(nr);
  for (int r = 0; r < nr; ++r) weight[r] = masses.at(kDofsPerPoint * particles[r / kDofsPerPoint] + r % kDofsPerPoint);
  int kd = 0;
  for (const auto& row : N)
    for (const auto& [i, ni] : row)
      for (const auto& [j, nj] : row) kd = std::max(kd, std::abs(i - j));
  const int ldab = kd + 1;  // LAPACK lower band storage: A(i, j), i >= j, at AB[(i - j) + j ldab]
  std::vector<double> AB(static_cast<size_t>(ldab) * nc, 0.0);
  for (int r = 0; r < nr; ++r)
    for (const auto& [i, ni] : N[r])
      for (const auto& [j, nj] : N[r])
        if (i >= j) AB[static_cast<size_t>(i - j) + static_cast<size_t>(j) * ldab] += ni * weight[r] * nj;
  std::vector<double> diagonal(nc);
  for (int i = 0; i < nc; ++i) diagonal[i] = AB[static_cast<size_t>(i) * ldab];
  // A is symmetric positive semi-definite; Cholesky fails exactly when the particles do not
  // determine every prescribed dof. Compare each pivot with the diagonal entry it started from.
  int info = 0;
  const char lower = 'L';
  dpbtrf_(&lower, &nc, &kd, AB.data(), &ldab, &info);
  int weak = info > 0 ? info - 1 : -1;
  for (int i = 0; info == 0 && i < nc && weak < 0; ++i) {
    const double pivot = AB[static_cast<size_t>(i) * ldab];
    if (!(pivot * pivot > 1e-12 * diagonal[i])) weak = i;
  }
  if (weak >= 0) {
    std::ostringstream os;
    os << "the bridging-scale projection cannot determine prescribed node " << prescribedNodes[weak / kDofsPerPoint]
       << " (" << componentName(weak % kDofsPerPoint) << "): its elements hold too few projection particles "
       << "(each prescribed node needs particles in its elements, and two unknowns need two particle positions)";
    throw InputError(os.str());
  }

  // P = A^-1 N^T M, solved for blocks of kBlock columns (particle dofs) at a time. A^-1 is dense,
  // but its entries decay geometrically with the distance between nodes (A is a well-conditioned
  // mass-like matrix), so P is numerically banded: an entry below tau = 2^-53 / nr is dropped.
  // Every row of P reproduces a constant field of its component exactly (the interpolation
  // contains the constants of u, v and theta), so |P_i|_1 >= 1 and the entries dropped from a row
  // sum to at most nr tau = 2^-53 <= 2^-53 |P_i|_1: the change of D-hat = P Q is bounded by the
  // unit round-off of the product itself.
  constexpr int kBlock = 64;
  const double tau = std::ldexp(1.0, -53) / nr;
  std::vector<int> ownedRow(nc, -1);  // dof of A -> its index in rows (or -1: not owned here)
  for (int i = 0; i < nc; ++i) {
    const GO g = kDofsPerPoint * prescribedNodes[i / kDofsPerPoint] + i % kDofsPerPoint;
    if (rowMap_->isNodeGlobalElement(g)) ownedRow[i] = static_cast<int>(rowMap_->getLocalElement(g));
  }
  std::vector<std::vector<GO>> cols(rows.size());
  std::vector<std::vector<double>> vals(rows.size());
  std::vector<double> B(static_cast<size_t>(nc) * kBlock);
  for (int r0 = 0; r0 < nr; r0 += kBlock) {
    const int nb = std::min(kBlock, nr - r0);
    std::fill(B.begin(), B.end(), 0.0);
    for (int c = 0; c < nb; ++c)  // column-major nc x nb: B(:, c) = N^T M e_(r0 + c)
      for (const auto& [i, ni] : N[r0 + c]) B[i + static_cast<size_t>(c) * nc] = ni * weight[r0 + c];
    dpbtrs_(&lower, &nc, &kd, &nb, AB.data(), &ldab, B.data(), &nc, &info);
    for (int c = 0; c < nb; ++c) {
      const GO col = kDofsPerPoint * particles[(r0 + c) / kDofsPerPoint] + (r0 + c) % kDofsPerPoint;
      for (int i = 0; i < nc; ++i) {
        const double value = B[i + static_cast<size_t>(c) * nc];
        if (ownedRow[i] < 0 || !(std::abs(value) >= tau)) continue;
        cols[ownedRow[i]].push_back(col);
        vals[ownedRow[i]].push_back(value);
      }
    }
  }
  std::vector<size_t> entries(rows.size());
  for (size_t k = 0; k < rows.size(); ++k) entries[k] = cols[k].size();
  auto P = rcp(new CrsMatrix(rowMap_, Teuchos::ArrayView<const size_t>(entries.data(), entries.size())));
  for (size_t k = 0; k < rows.size(); ++k)
    P->insertGlobalValues(rows[k], static_cast<LO>(cols[k].size()), vals[k].data(), cols[k].data());
  P->fillComplete(particleDofMap, rowMap_);
  P_ = P;
}

void BridgingScaleProjection::apply(const Vector& q, Vector& dhat) const { P_->apply(q, dhat); }

}  // namespace grainbridge::coupling
