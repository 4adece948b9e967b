#pragma once
/// \file ArlequinCoupling.hpp
/// \brief The Arlequin (bridging domain) coupling: both models over the whole overlap with
/// partitioned energies, tied by a weak compatibility constraint.

#include "grainbridge/coupling/ContinuumSide.hpp"
#include "grainbridge/coupling/CouplingStrategy.hpp"
#include "grainbridge/coupling/EnergyPartition.hpp"

namespace grainbridge::coupling {

/// \brief Coupling -> Strategy = "Arlequin".
///
/// Reads Coupling -> Arlequin: "Overlap Start" s, "Overlap End" e (the mesh starts at s, the chain
/// ends at or before e), "Enforcement" (Lagrange Multipliers | Penalty), "Penalty Factor"; and
/// Coupling -> Energy Partition over [s, e]. With Coupling -> Continuum Side = Left the mirror
/// image: e < s, the mesh ends at s and the chain starts at or after e (ContinuumSide). Every particle and node stays an unknown; the
/// compatibility q_alpha = u^h(x_alpha) of the overlap particles is imposed weakly with
/// multipliers interpolated by the FE shape functions (one per dof of each node whose elements
/// hold overlap particles):
///
///   g_a = sum_alpha N_a(x_alpha) (q_alpha - sum_b N_b(x_alpha) d_b) = 0,
///
/// i.e. C_DE = N^T, C_FE = -N^T N with N the interpolation at the overlap particles.
class ArlequinCoupling final : public CouplingStrategy {
 public:
  explicit ArlequinCoupling(Teuchos::ParameterList& coupling);
  static Teuchos::RCP<const Teuchos::ParameterList> getValidParameters();
  std::string name() const override { return "Arlequin"; }
  CouplingLayout layout(const CoupledGeometry& geometry) const override;

 private:
  double start_, end_;
  ContinuumSide side_;
  CouplingLayout::Enforcement enforcement_;
  double penaltyFactor_;
  EnergyPartition partition_;
};

}  // namespace grainbridge::coupling
