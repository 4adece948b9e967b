#pragma once
/// \file BridgingScaleCoupling.hpp
/// \brief The seed's coupling: ghost particles driven by the continuum (eqs. 25-27), prescribed
/// nodes driven by the particles (the bridging-scale projection), energies partitioned over the
/// ghost overlap (eqs. 28-29).

#include "grainbridge/coupling/CouplingStrategy.hpp"
#include "grainbridge/coupling/EnergyPartition.hpp"
#include "grainbridge/coupling/OverlapRegions.hpp"

namespace grainbridge::coupling {

/// \brief Coupling -> Strategy = "Bridging Scale" (Fig. 4).
///
/// Reads Coupling -> Regions (OverlapRegions: a, b, c) and Coupling -> Energy Partition
/// (EnergyPartition over [b', c], b' the first node beyond b: the element between the last driven
/// node b and b' carries no continuum energy, so that node b, which the projection spreads over
/// the particles of B-hat, receives no unbalanced force in a uniform state; see
/// docs/theory/coupling.md, "ghost forces"). Ghost particles (b, c] follow N d
/// (GhostParticleInterpolation), the nodes of [a, b] follow P q (BridgingScaleProjection of the
/// particles of [a, b]). No constraint remains: the unknowns are the free particles Q and the free
/// nodes D, and the equations of motion are those of the energy (28)-(29) with the chain rule
/// through both maps (docs/theory/coupling.md).
class BridgingScaleCoupling final : public CouplingStrategy {
 public:
  explicit BridgingScaleCoupling(Teuchos::ParameterList& coupling);
  std::string name() const override { return "Bridging Scale"; }
  CouplingLayout layout(const CoupledGeometry& geometry) const override;

 private:
  OverlapRegions regions_;
  Teuchos::ParameterList partitionList_;  ///< validated Coupling -> Energy Partition
};

}  // namespace grainbridge::coupling
