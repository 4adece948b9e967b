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
///   q_x(alpha) = sum_a N_a u_a,  omega(alpha) = sum_a N_a theta_a,
///   q_y(alpha) = sum_a N_a v_a + (h/2) xi (1 - xi) (theta_a - theta_b)   (eqs. 25-27),
///
/// with N_a the linear hat functions of the element (a, b) of length h containing x_alpha,
/// xi = (x_alpha - x_a) / h, and the particle centroid on the beam axis (x2 = 0). The quadratic
/// term is the element's interdependent (shear-free) transverse field: with it the ghosts follow
/// a bent element without slip (v' = theta between them), where linear v would shear every ghost
/// bond and lock the bending of the overlap (docs/theory/coupling.md, "ghost interpolation").
/// It vanishes at the nodes and for equal nodal rotations, so linear fields and rigid motions are
/// interpolated as by the hats. Free and prescribed nodes are columns alike: the split into N_QD
/// and N_QD-hat is the FE DofSplit's. Assembled once.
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
  /// weights (N_e(x), N_e+1(x)); returns false if x is outside the mesh (by more than 1e-12 of
  /// the end element: closer, it is on the end node).
  static bool locate(const std::vector<double>& nodes, double x, long long& element, double& wLeft,
                     double& wRight);

  /// The interpolation at x as a 3 x 6 row-major matrix S: (u, v, theta)(x) = S [d_a; d_b] with
  /// d_a = (u, v, theta) of the element's left node; false if x is outside the mesh.
  static bool shapeMatrix(const std::vector<double>& nodes, double x, long long& element, double* S);

 private:
  RCP<const Map> rowMap_;
  RCP<const CrsMatrix> N_;
};

}  // namespace grainbridge::coupling
