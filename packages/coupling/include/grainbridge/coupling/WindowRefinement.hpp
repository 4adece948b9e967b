#pragma once
/// \file WindowRefinement.hpp
/// \brief The DE window of a coupled scene grown toward the continuum by whole elements, and a
/// run's state moved onto the grown window (issue 15, refinement; the seed's Fig. 3c: the
/// particle region is extended where the body shears the material).

#include <Teuchos_ParameterList.hpp>
#include <Thyra_VectorBase.hpp>

#include "grainbridge/core/TopologyChange.hpp"
#include "grainbridge/core/Types.hpp"

namespace grainbridge::coupling {

class CoupledModelEvaluator;

/// \brief Growing the particle region of a coupled bar by k elements of the continuum.
///
/// *Geometry.* Let s = sign() x increase toward the continuum (ContinuumSide), d be the particle
/// spacing of the uniform chain and h_1 .. h_k the lengths of the k elements at the mesh's
/// particle end, each a whole number p_j = h_j / d of spacings, L = sum_j h_j. Growing by k
/// elements moves everything that separates the regions by L in s: the three region bounds a,
/// b, c (Coupling -> Regions), the mesh's end on the particles' side (its k elements there and
/// their k nodes are removed) and the chain's end on the continuum's side (sum_j p_j particles are
/// added there, at spacing d, so that they sit where the removed elements were). So the new
/// layout is the old one with the roles of a strip of length L changed: continuum-only -> ghost
/// overlap -> prescribed overlap -> particles only. Why whole elements and p_j integer: the nodes
/// that remain are kept (nothing is re-meshed or interpolated between meshes; docs/adaptivity.md)
/// and the chain stays uniform. A uniform mesh stays in its uniform form (Start, End, Number of
/// Elements; its nodes are rebuilt from them, so they move by round-off); a graded or explicit one
/// becomes the Node Coordinates that remain, bit for bit. The grown regions must again fit the mesh (the prescribed overlap [a, b] of whole
/// elements, OverlapRegions): on a mesh whose elements are equal over the overlap and the strip
/// the window grows into (a fine band, coarse elements beyond) they do, and where the band ends
/// the grown model is refused, which AdaptiveWindow reports as the mesh's limit.
///
/// *Ids.* On the Left (continuum at small x), the new particles come before the old ones:
/// particle i becomes i + sum_j p_j, the striker (the point after the last particle) too, and the
/// last k nodes go. On the Right, particles keep their ids, new ones follow, and the first k
/// nodes go: node n becomes n - k. Boundary conditions move with their points; one on a removed
/// node is refused; the chain's Unbonded Pairs move with their bonds.
///
/// *State.* A kept particle or node keeps its displacement, velocity and acceleration, a kept
/// cell (bond, element) its committed and trial history (CoupledModelEvaluator::takeHistory);
/// a new particle takes the old continuum's field at its reference position through the ghost
/// interpolation of eqs. (25)-(27) (GhostParticleInterpolation::shapeMatrix: hats for u and
/// theta, the interdependent quadratic term for v), for x, x' and x'' alike; new bonds start
/// intact (their law's initial history). The unknowns of the new model are then its free dofs
/// (restrictToUnknowns): the ghosts and the driven nodes of the new overlap follow from them.
/// For a state the continuum carries exactly (fields linear in each element: a uniform strain
/// and a uniform velocity) with a continuum calibrated to the chain, T + U does not change.
///
/// Refused (InputError naming the entry): k < 1; k elements or more than the mesh has; a chain with
/// per-particle radii or a non-constant property distribution, of a particle or a bond (the new
/// ones' values, and the redrawn ones of the shifted particles, would differ); an h_j / d not an
/// integer (to 1e-9); a
/// grown window that the new coupled model refuses (the overlap would leave the mesh), with its
/// reason.
class WindowRefinement {
 public:
  /// The lists a coupled model is built from (CoupledModelEvaluator(de, fe, coupling, comm)),
  /// before that constructor calibrates the continuum.
  struct Scene {
    Teuchos::ParameterList particles, continuum, coupling;
  };

  /// \p scene grown by \p elements elements; the lists are read, not changed.
  WindowRefinement(const Scene& scene, int elements);

  /// The lists of the grown window (build its coupled model from copies: the constructor
  /// calibrates the continuum list it is given).
  const Scene& refined() const { return refined_; }
  /// Old -> new ids of the particle module's points (the striker included) and of the nodes.
  const TopologyChange& particleChange() const { return particleChange_; }
  const TopologyChange& nodeChange() const { return nodeChange_; }
  int elements() const { return elements_; }
  /// Particles added (sum_j p_j).
  long long newParticles() const { return particleChange_.numNewPoints(); }

  /// The state moved onto the grown window.
  struct State {
    RCP<Thyra::VectorBase<double>> x, xDot, xDotDot;
  };
  /// Collective: the coupled state (\p x, \p xDot, \p xDotDot) at \p t of \p from (the model of
  /// the scene) as the unknowns of \p to (the model of refined()), and \p from's history moved
  /// onto \p to's cells.
  State transfer(const CoupledModelEvaluator& from, CoupledModelEvaluator& to, const Thyra::VectorBase<double>& x,
                 const Thyra::VectorBase<double>& xDot, const Thyra::VectorBase<double>& xDotDot, double t) const;

 private:
  int elements_ = 0;
  Scene refined_;
  TopologyChange particleChange_, nodeChange_;
};

}  // namespace grainbridge::coupling
