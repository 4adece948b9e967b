#pragma once
/// \file OverlapRegions.hpp
/// \brief The four regions of the seed's Fig. 4 along the chain and the role each particle and
/// node plays in them.

#include <vector>

#include <Teuchos_ParameterList.hpp>

#include "grainbridge/coupling/ContinuumSide.hpp"

namespace grainbridge::coupling {

/// \brief Fig. 4, with the particles on the left and the continuum on the right
/// (Coupling -> Continuum Side = Right, the default):
///
///   B^DE = [x_0, a)   pure particles
///   B-hat^h = [a, b]  FE nodes prescribed by the particles (D-hat = P Q), particles free
///   B-tilde^h = (b, c] ghost particles (Q-hat = N D), FE nodes free
///   B-bar^h = (c, ...) pure continuum
///
/// or its mirror image (Continuum Side = Left): B-bar^h = (..., c), B-tilde^h = [c, b),
/// B-hat^h = [b, a], B^DE = (a, x_end]. Both are the same regions along s = sign x
/// (ContinuumSide), which increases from the particles toward the continuum; classify() works in s.
///
/// Scene sublist "Regions": "Prescribed Overlap Start" a, "Ghost Overlap Start" b,
/// "Ghost Overlap End" c, with a <= b <= c on the Right and a >= b >= c on the Left (an empty
/// B-hat has a = b, an empty B-tilde b = c).
/// Decisions (docs/design-notes-coupling.md): the node at b belongs to B-hat (prescribed); when
/// B-hat is not empty, a and b must be nodes, so that B-hat is a union of whole elements whose
/// particles determine its nodes; the mesh starts at a (ends at a, on the Left); the chain ends at
/// or before c (starts at or after c, on the Left).
class OverlapRegions {
 public:
  /// Who does what, as indices into the particle and node lists.
  struct Roles {
    std::vector<long long> freeParticles, ghostParticles, projectionParticles;
    std::vector<long long> prescribedNodes, freeNodes;
  };

  /// Reads and validates a "Regions" list for the layout's orientation \p side (InputError naming
  /// the parameter).
  explicit OverlapRegions(Teuchos::ParameterList& regions, ContinuumSide side = ContinuumSide());
  static Teuchos::RCP<const Teuchos::ParameterList> getValidParameters();

  /// Classifies particles and nodes (both increasing in x); InputError for a layout that does not
  /// fit the regions (a node in B^DE, a particle in B-bar, a and b not on nodes, ...), naming the
  /// particle or node and its x.
  Roles classify(const std::vector<double>& particles, const std::vector<double>& nodes) const;

  double prescribedStart() const { return a_; }
  double ghostStart() const { return b_; }
  double ghostEnd() const { return c_; }
  const ContinuumSide& side() const { return side_; }

 private:
  double a_, b_, c_;
  ContinuumSide side_;
};

}  // namespace grainbridge::coupling
