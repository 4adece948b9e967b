#pragma once
/// \file BridgingScaleProjection.hpp
/// \brief The prescribed FE nodes of the overlap as a function of the free particles:
/// D-hat = P Q, a mass-weighted least-squares projection of the particle motion onto the FE
/// shape functions (the bridging-scale projection).

#include <vector>

#include "grainbridge/core/Types.hpp"

namespace grainbridge::coupling {

/// \brief P such that D-hat = P Q.
///
/// The nodal dofs d of the prescribed nodes A minimise the kinetic-energy-weighted misfit over
/// the projection particles S,
///
///   J = sum_{alpha in S} sum_k m_k(alpha) (q_k(alpha) - (N d)_k(alpha))^2,
///
/// (m_x = m_y = m, m_rotation = m_omega), so that (N^T M N) d = N^T M q and P = (N^T M N)^-1 N^T M.
/// N is the element interpolation the ghosts follow (GhostParticleInterpolation::shapeMatrix:
/// linear u and theta, v linear plus the shear-free quadratic term in the nodal rotations), so a
/// particle motion the elements can represent (rigid, stretch, uniform curvature) is recovered
/// exactly; a particle contributes only to the prescribed nodes of the element containing it.
///
/// The normal matrix N^T M N is banded (nodes couple only through a shared element) and is
/// factored once by LAPACK's banded Cholesky; P is solved for blocks of columns. Its inverse is
/// dense but decays geometrically away from the diagonal, so entries below 2^-53 / (number of
/// particle dofs) are dropped: every row reproduces constants (|P_i|_1 >= 1), so what is dropped
/// changes D-hat by less than the unit round-off of P Q itself, and P is stored with a bandwidth
/// that does not grow with the overlap (docs/theory/coupling.md, "Sparse projection"). Setup costs
/// O(n_A n_S kd) flops and O(nnz(P)) memory. P is a Tpetra CrsMatrix: rows the prescribed nodes'
/// dofs (distributed like the FE module), domain the DE chain's owned all-dof map. If the particles do not determine every prescribed
/// node (a node without a particle in its elements, or a single particle position for two
/// unknowns) the projection is refused with an InputError naming the node.
class BridgingScaleProjection {
 public:
  /// \param prescribedNodes the nodes A (FE indices, the same list on every rank);
  /// \param particles the projection particles S (DE indices);
  /// \param particlePositions, \param particleMasses reference x and (m, m, m_omega) of every
  /// particle (3 entries per particle); \param particleDofMap, \param nodeDofMap the owned
  /// all-dof maps of the two modules; \param nodes the FE node coordinates.
  BridgingScaleProjection(const std::vector<long long>& prescribedNodes,
                          const std::vector<long long>& particles,
                          const std::vector<double>& particlePositions,
                          const std::vector<double>& particleMasses,
                          const RCP<const Map>& particleDofMap, const std::vector<double>& nodes,
                          const RCP<const Map>& nodeDofMap);

  /// dhat = P q: \p q on the DE owned all-dof map, \p dhat on rowMap().
  void apply(const Vector& q, Vector& dhat) const;
  /// The prescribed nodes' dofs this rank owns (a subset of the FE owned all-dof map).
  const RCP<const Map>& rowMap() const { return rowMap_; }
  const RCP<const CrsMatrix>& matrix() const { return P_; }

 private:
  RCP<const Map> rowMap_;
  RCP<const CrsMatrix> P_;
};

}  // namespace grainbridge::coupling
