#pragma once
/// \file InterfaceCoupling.hpp
/// \brief The baseline without overlap: the last particle and the first node share their dofs.

#include "grainbridge/coupling/ContinuumSide.hpp"
#include "grainbridge/coupling/CouplingStrategy.hpp"

namespace grainbridge::coupling {

/// \brief Coupling -> Strategy = "Interface".
///
/// The mesh must start at the centre of the last particle; node 0 is driven by that particle
/// (d_0 = q_last), no energy is shared (all weights 1). It is the sharp interface whose artificial
/// boundary effect the overlap methods exist to remove. With Coupling -> Continuum Side = Left the
/// mirror image: the mesh ends at the first particle, whose dofs its last node shares.
class InterfaceCoupling final : public CouplingStrategy {
 public:
  explicit InterfaceCoupling(ContinuumSide side = ContinuumSide()) : side_(side) {}
  std::string name() const override { return "Interface"; }
  CouplingLayout layout(const CoupledGeometry& geometry) const override;

 private:
  ContinuumSide side_;
};

}  // namespace grainbridge::coupling
