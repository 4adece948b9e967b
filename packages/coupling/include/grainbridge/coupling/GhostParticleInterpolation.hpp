#pragma once
/// \file GhostParticleInterpolation.hpp
/// \brief The shape-function operator that moves ghost particles with the continuum,
/// seed eqs. (25)-(27): Q-hat = N_QD D + N_QD-hat D-hat.

#include <vector>

#include "grainbridge/core/Types.hpp"

namespace grainbridge::coupling {

/// \brief Sparse operator N from the FE nodal dofs (u, v, theta of every node, all-dof
/// numbering 3 a + k) to the dofs of the ghost particles (q_x, q_y, omega of particle alpha,
/// numbering 3 alpha + k of the DE chain):
///
///   q_k(alpha) = sum_a N_a(x_alpha) d_k(a),   k = x/u, y/v, rotation/theta  (eqs. 25-27).
///
/// The micropolar element interpolates u, v and theta linearly (docs/theory/micropolar-beam.md),
/// and a particle centroid lies on the beam axis (x2 = 0), so N_a are the linear hat functions of
/// the element containing x_alpha for all three components. Free and prescribed nodes are columns
/// alike: the split into N_QD and N_QD-hat is the FE DofSplit's. Assembled once.
///
/// Rows are distributed like the DE chain's particles (the rank owning a ghost particle owns its
/// three rows); the domain is the FE module's owned all-dof map, so applying N communicates the
/// nodal values a rank needs.
class GhostParticleInterpolation {
 public:
  /// \param ghosts indices of the ghost particles (the same list on every rank);
  /// \param particlePositions reference x of every particle of the chain;
  /// \param particleDofMap the DE chain's owned all-dof map (3 per particle);
  /// \param nodes reference x of the FE nodes, increasing;
  /// \param nodeDofMap the FE module's owned all-dof map (3 per node).
  /// Throws InputError naming the particle if a ghost lies outside every element.
  GhostParticleInterpolation(const std::vector<long long>& ghosts,
                             const std::vector<double>& particlePositions,
                             const RCP<const Map>& particleDofMap, const std::vector<double>& nodes,
                             const RCP<const Map>& nodeDofMap);

  /// qhat = N d: \p d on the FE owned all-dof map, \p qhat on rowMap().
  void apply(const Vector& d, Vector& qhat) const;
  /// The ghost dofs this rank owns (a subset of the DE chain's owned all-dof map).
  const RCP<const Map>& rowMap() const { return rowMap_; }
  const RCP<const CrsMatrix>& matrix() const { return N_; }

  /// The element e with nodes[e] <= x <= nodes[e + 1] (the left one at a shared node) and the
  /// weights (N_e(x), N_e+1(x)); returns false if x is outside the mesh.
  static bool locate(const std::vector<double>& nodes, double x, long long& element, double& wLeft,
                     double& wRight);

 private:
  RCP<const Map> rowMap_;
  RCP<const CrsMatrix> N_;
};

}  // namespace grainbridge::coupling
